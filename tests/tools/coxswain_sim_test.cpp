// coxswain-sim as a user runs it: the JSON figures, the CSV and PNG files,
// and clear errors for bad input.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

const std::string kSim = std::string(COXSWAIN_BINARY_DIR) + "/server/tools/coxswain-sim";

// Runs a command, returns its exit code and what it printed (stdout + stderr).
int RunSim(const std::string& args, std::string* out) {
  FILE* p = popen((kSim + " " + args + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  out->clear();
  while (size_t n = fread(buf, 1, sizeof buf, p)) out->append(buf, n);
  const int status = pclose(p);
  return WEXITSTATUS(status);
}

std::filesystem::path TempDir() {
  auto d = std::filesystem::temp_directory_path() /
           ("coxswain-sim-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

TEST(CoxswainSim, FloatPrintsOneJsonObjectWithDraftRollAndPitch) {
  std::string out;
  ASSERT_EQ(RunSim("manoeuvre float --json", &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("manoeuvre"), "float");
  EXPECT_GT(j.at("draft_m").get<double>(), 0.15);
  EXPECT_LT(j.at("roll_deg").get<double>(), 2.0);
  EXPECT_LT(j.at("pitch_deg").get<double>(), 2.0);
}

TEST(CoxswainSim, BrakeWritesCsvAndTrackPlot) {
  const auto dir = TempDir();
  std::string out;
  const auto csv = dir / "brake.csv", png = dir / "brake.png";
  ASSERT_EQ(RunSim("manoeuvre brake --rate 120 --csv " + csv.string() + " --plot " + png.string(), &out), 0)
      << out;
  EXPECT_NE(out.find("time_to_3kn_s"), std::string::npos) << out;
  std::ifstream f(csv);
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,z_m,speed_kn", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(f, line);) ++rows;
  EXPECT_GT(rows, 60 * 10);  // 60 Hz for well over 10 s
  ASSERT_TRUE(std::filesystem::exists(png));
  std::ifstream img(png, std::ios::binary);
  char magic[8] = {};
  img.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::filesystem::remove_all(dir);
}

TEST(CoxswainSim, BadBoatFileNamesTheFileAndExitsNonZero) {
  const auto dir = TempDir();
  const auto boat = dir / "bad.json";
  std::ofstream(boat) << R"({"hull": {"cube_size_m": -1}})";
  std::string out;
  EXPECT_NE(RunSim("manoeuvre float --boat " + boat.string(), &out), 0);
  EXPECT_NE(out.find("bad.json"), std::string::npos) << out;
  EXPECT_NE(out.find("cube_size_m"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

TEST(CoxswainSim, UnknownManoeuvreAndUnwritablePlotAreRefused) {
  std::string out;
  EXPECT_NE(RunSim("manoeuvre sideways", &out), 0);
  EXPECT_NE(out.find("sideways"), std::string::npos) << out;
  EXPECT_NE(RunSim("manoeuvre float --plot /nonexistent-dir/x.png", &out), 0);
  EXPECT_NE(out.find("cannot write plot"), std::string::npos) << out;
}

TEST(CoxswainSim, HelpListsTheManoeuvreOptions) {
  std::string out;
  EXPECT_EQ(RunSim("manoeuvre --help", &out), 0);
  for (const char* opt : {"--boat", "--cube-size", "--rate", "--csv", "--plot", "--json"}) {
    EXPECT_NE(out.find(opt), std::string::npos) << opt;
  }
}

}  // namespace

namespace {

// Rows of the plot's upper right panel (the first time-series panel) that
// have pixels of the curve colour (BGR 200, 90, 20) in them.
int CurveRowsTopRight(const std::filesystem::path& png) {
  const cv::Mat img = cv::imread(png.string());
  if (img.empty()) return -1;
  int rows = 0;
  for (int y = 72; y < 338; ++y) {
    bool hit = false;
    for (int x = 802; x < 1358 && !hit; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      hit = std::abs(p[0] - 200) < 40 && std::abs(p[1] - 90) < 40 && std::abs(p[2] - 20) < 40;
    }
    rows += hit;
  }
  return rows;
}

}  // namespace

// Float and swell measure heave: their plot shows the CoM height moving (a
// curve across many rows), not a flat speed line.
TEST(CoxswainSim, FloatAndSwellPlotsShowTheHeave) {
  const auto dir = TempDir();
  for (const char* m : {"float", "swell"}) {
    std::string out;
    const auto png = dir / (std::string(m) + ".png");
    ASSERT_EQ(RunSim(std::string("manoeuvre ") + m + " --rate 120 --plot " + png.string(), &out), 0) << out;
    EXPECT_GT(CurveRowsTopRight(png), 15) << m << ": no heave curve in the upper right panel";
  }
  // A driving manoeuvre keeps its speed panel (speed rises through the panel).
  std::string out;
  const auto accel = dir / "accel.png";
  ASSERT_EQ(RunSim("manoeuvre accel --rate 120 --plot " + accel.string(), &out), 0) << out;
  EXPECT_GT(CurveRowsTopRight(accel), 100);
  std::filesystem::remove_all(dir);
}
