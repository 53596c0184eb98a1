// coxswain-channel: one visual channel. Offline (--scene) or live (--server).
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "boat/boat_config.h"
#include "channel/camera.h"
#include "channel/renderer.h"
#include "channel/scene.h"

int main(int argc, char** argv) {
  CLI::App app{"coxswain-channel: renders one visual channel offscreen"};
  std::string scene_file, snapshot, camera = "helm", size = "1280x1024";
  double yaw = 0, fov_h = 90;
  uint32_t boat = 1;
  app.add_option("--scene", scene_file);
  app.add_option("--snapshot", snapshot);
  app.add_option("--camera", camera);
  app.add_option("--size", size);
  app.add_option("--yaw-offset", yaw);
  app.add_option("--fov-h", fov_h);
  app.add_option("--boat", boat);
  CLI11_PARSE(app, argc, argv);
  cox::channel::CameraDef cam;
  cam.mode = cox::channel::ParseCameraMode(camera);
  std::sscanf(size.c_str(), "%dx%d", &cam.width_px, &cam.height_px);
  cam.yaw_offset_deg = yaw;
  cam.fov_h_deg = fov_h;
  cam.boat_id = boat;
  const auto cfg = cox::boat::DefaultBoatConfig();
  cam.helm_point_m = cfg.helm_point_m;
  cox::channel::Scene scene = cox::channel::LoadSceneFile(scene_file);
  cox::channel::Renderer r(cam.width_px, cam.height_px, cox::boat::BuildHull(cfg));
  spdlog::info("GL {}", r.GlInfo());
  cv::Mat img;
  for (int i = 0; i < 3; ++i) {
    r.Render(scene, cam, &img);
    spdlog::info("draw {:.1f} ms readback {:.1f} ms, quads {}", r.stats().draw_ms,
                 r.stats().readback_ms, r.stats().hull_quads);
  }
  cv::imwrite(snapshot, img);
  return 0;
}
