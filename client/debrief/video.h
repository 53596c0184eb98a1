#pragma once
/// The debrief video: frame n shows sim time from + n / fps, rendered with
/// the channel renderer (OSMesa) from poses interpolated between the recorded
/// States, from the helm, chase or top camera of one boat, or as a 2x2
/// layout (helm, chase, top, live plots). The renderer runs on the calling
/// thread; a second thread draws the HUD and feeds ffmpeg (mp4_writer.h),
/// which encodes on its own threads, behind a short queue that blocks when
/// full (every frame counts, none is dropped).

#include <atomic>
#include <functional>
#include <string>

#include "debrief/exercise.h"
#include "debrief/mp4_writer.h"

namespace cox::debrief {

enum class Layout { kHelm, kChase, kTop, kQuad };
/// "helm", "chase", "top", "2x2" (or "quad"). Throws std::invalid_argument.
Layout ParseLayout(const std::string& name);
const char* LayoutName(Layout l);

struct VideoOptions {
  std::string path;  ///< the MP4
  Layout layout{Layout::kChase};
  int width_px{1280}, height_px{720};  ///< even
  double fps{30.0};                    ///< frames per sim second
  double from_s{0}, to_s{0};           ///< sim time range
  uint32_t boat_id{1};
  Mp4Options mp4;
  size_t queue_frames{4};  ///< rendered frames waiting for the encoder thread
  /// Sea grid segments per ring (channel::RenderSettings): the renderer's
  /// cost is mostly triangles on llvmpipe; 192 is the live channel's.
  int sea_segments{192};
};

struct VideoStats {
  long frames{0};
  double wall_s{0};
  double render_ms_mean{0};  ///< renderer, per frame (all cameras of a 2x2)
  double encode_wait_ms{0};  ///< time the renderer waited for a free queue slot
};

/// Frames of a range: round((to - from) fps), at least 1.
long FrameCount(double from_s, double to_s, double fps);

/// Renders and encodes the video. `progress(done, total)` is called after
/// each frame is encoded; `stop` cancels (the partial file is removed and
/// Mp4Error "cancelled" thrown). Throws Mp4Error, channel::GlError.
VideoStats MakeVideo(const Exercise& ex, const VideoOptions& o,
                     const std::function<void(long, long)>& progress,
                     const std::atomic<bool>& stop);

}  // namespace cox::debrief
