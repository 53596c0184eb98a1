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
// have pixels of colour `bgr` (within 40 per channel) in them.
int RowsTopRight(const std::filesystem::path& png, cv::Vec3b bgr = {200, 90, 20}, int tol = 40) {
  const cv::Mat img = cv::imread(png.string());
  if (img.empty()) return -1;
  int rows = 0;
  for (int y = 72; y < 338; ++y) {
    bool hit = false;
    for (int x = 802; x < 1358 && !hit; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      hit = std::abs(p[0] - bgr[0]) < tol && std::abs(p[1] - bgr[1]) < tol && std::abs(p[2] - bgr[2]) < tol;
    }
    rows += hit;
  }
  return rows;
}

}  // namespace

// Float and swell measure heave: their plot shows the CoM height (blue) with
// the sea surface under it (grey), not a speed line; in a swell the CoM
// heaves across many rows. A driving manoeuvre keeps its speed panel.
TEST(CoxswainSim, FloatAndSwellPlotsShowTheHeave) {
  const auto dir = TempDir();
  std::string out;
  const auto swell = dir / "swell.png", flat = dir / "float.png", accel = dir / "accel.png";
  ASSERT_EQ(RunSim("manoeuvre swell --rate 120 --plot " + swell.string(), &out), 0) << out;
  EXPECT_GT(RowsTopRight(swell), 15) << "no heave curve in the swell plot";
  EXPECT_GT(RowsTopRight(swell, {160, 160, 160}, 40), 15) << "no sea surface curve in the swell plot";
  ASSERT_EQ(RunSim("manoeuvre float --rate 120 --plot " + flat.string(), &out), 0) << out;
  EXPECT_GE(RowsTopRight(flat), 1) << "no CoM line in the float plot";
  EXPECT_GE(RowsTopRight(flat, {160, 160, 160}, 40), 1) << "no sea surface line in the float plot";
  ASSERT_EQ(RunSim("manoeuvre accel --rate 120 --plot " + accel.string(), &out), 0) << out;
  EXPECT_GT(RowsTopRight(accel), 100);
  EXPECT_EQ(RowsTopRight(accel, {160, 160, 160}, 40), 0) << "the accel plot has a sea surface line";
  std::filesystem::remove_all(dir);
}
