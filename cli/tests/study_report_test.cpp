// galata study report, loaded in headless Chromium (Debian's chromium, scripts/install-deps.sh):
// the DOM Chromium builds from the page has one cell per grid point, each showing its record's
// worst disk margin, a failure mark and a table row for every point not analysed; its
// screenshot is a drawn page, not a blank one.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>

#include "cli_test_support.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace {

using namespace galata::cli::testing;
namespace fs = std::filesystem;

// Chromium as root in this sandbox: no sandbox, no GPU, none of its background connections
// (the network is closed), a fresh profile.
std::string Chromium(const fs::path& profile) {
  return "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
         "--disable-component-update --disable-sync --user-data-dir=" + profile.string();
}

// A decoded 8-bit RGB or RGBA PNG, non-interlaced (what Chromium's screenshots are).
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;  // rows top to bottom, unfiltered
};

std::uint32_t BigEndian(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

Image DecodePng(const std::string& file) {
  Image img;
  if (file.size() < 8 || file.compare(1, 3, "PNG") != 0) return img;
  std::string idat;
  int bit_depth = 0, colour = 0, interlace = 0;
  for (std::size_t at = 8; at + 8 <= file.size();) {
    const std::uint32_t length = BigEndian(file, at);
    const std::string type = file.substr(at + 4, 4);
    if (at + 12 + length > file.size()) return Image{};
    if (type == "IHDR") {
      img.width = static_cast<int>(BigEndian(file, at + 8));
      img.height = static_cast<int>(BigEndian(file, at + 12));
      bit_depth = std::uint8_t(file[at + 16]);
      colour = std::uint8_t(file[at + 17]);
      interlace = std::uint8_t(file[at + 20]);
    } else if (type == "IDAT") {
      idat.append(file, at + 8, length);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + length;
  }
  if (bit_depth != 8 || interlace != 0 || (colour != 2 && colour != 6)) return Image{};
  img.channels = colour == 2 ? 3 : 4;
  const std::size_t stride = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.channels);
  std::vector<std::uint8_t> raw((stride + 1) * static_cast<std::size_t>(img.height));
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())) != Z_OK ||
      size != raw.size())
    return Image{};
  img.pixels.assign(stride * static_cast<std::size_t>(img.height), 0);
  const std::size_t bpp = static_cast<std::size_t>(img.channels);
  for (std::size_t y = 0; y < static_cast<std::size_t>(img.height); ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* out = &img.pixels[y * stride];
    const std::uint8_t* up = y > 0 ? &img.pixels[(y - 1) * stride] : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= bpp ? out[x - bpp] : 0, b = up ? up[x] : 0, c = (up && x >= bpp) ? up[x - bpp] : 0;
      int predicted = 0;
      switch (filter) {
        case 0: predicted = 0; break;
        case 1: predicted = a; break;
        case 2: predicted = b; break;
        case 3: predicted = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predicted = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default: return Image{};
      }
      out[x] = static_cast<std::uint8_t>(in[x] + predicted);
    }
  }
  return img;
}

int Count(const std::string& text, const std::regex& pattern) {
  return static_cast<int>(std::distance(std::sregex_iterator(text.begin(), text.end(), pattern), std::sregex_iterator()));
}

class CliStudyReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = WorkDir() / "report-study";
    fs::remove_all(folder_);
    // 5 altitudes x 7 airspeeds from 40 m/s (below the stall: those points do not trim).
    const std::string study = WriteInput(
        "report-study.yaml", "model: " + galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml") +
                                 "\nsweep:\n  design: grid\n  variables:\n"
                                 "    altitude_m: {from: 0, to: 6000, count: 5}\n"
                                 "    airspeed_m_s: {from: 40, to: 160, count: 7}\n"
                                 "trim: {solver: newton}\n"
                                 "analyses:\n  per_loop: [disk_margins]\n  loops:\n"
                                 "    - {name: bank, axis: lateral, inputs: [aileron_rad], outputs: [phi_rad], gain: 0.5}\n"
                                 "    - {name: yaw, axis: lateral, inputs: [rudder_rad], outputs: [r_rad_s], gain: 1.0, feedback: positive}\n");
    const Output run = RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + folder_.string());
    ASSERT_EQ(run.code, 0) << run.err;
    const Output report = RunCommand(Galata() + " study report " + folder_.string());
    ASSERT_EQ(report.code, 0) << report.err;
    ASSERT_NE(report.out.find("35 points"), std::string::npos) << report.out;
    const fs::path profile = WorkDir() / "chromium-profile";
    fs::remove_all(profile);
    const Output dom = RunCommand(Chromium(profile) + " --dump-dom file://" + fs::absolute(folder_ / "report.html").string());
    ASSERT_EQ(dom.code, 0) << "chromium (Debian chromium, scripts/install-deps.sh) failed: " << dom.err;
    dom_ = dom.out;
  }
  static fs::path folder_;
  static std::string dom_;
};
fs::path CliStudyReport::folder_;
std::string CliStudyReport::dom_;

// The records, by point: the worst disk margin over the loops and whether it was analysed.
struct Recorded {
  std::string status;
  double worst_alpha = 1e300;
  double altitude_m = 0.0, airspeed_m_s = 0.0;
};
std::map<std::string, Recorded> ReadRecords(const fs::path& folder) {
  std::map<std::string, Recorded> out;
  std::ifstream in(folder / "records.jsonl");
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json r = nlohmann::json::parse(line);
    Recorded& p = out[r["point_id"].get<std::string>()];
    p.status = r["status"];
    p.altitude_m = r["condition"]["altitude_m"];
    p.airspeed_m_s = r["condition"]["airspeed_m_s"];
    if (p.status == "analysed")
      for (const auto& loop : r["analysis"]["loops"])
        for (const auto& d : loop["disk_margins"]) p.worst_alpha = std::min(p.worst_alpha, d["alpha"].get<double>());
  }
  return out;
}

TEST_F(CliStudyReport, ChromiumBuildsOneCellPerPointWithItsWorstDiskMargin) {
  const std::map<std::string, Recorded> records = ReadRecords(folder_);
  ASSERT_EQ(records.size(), 35u);
  EXPECT_NE(dom_.find("data-points=\"35\""), std::string::npos);
  // The disk-margin map's section, as Chromium parsed it: an <svg> inside the HTML document.
  const std::size_t start = dom_.find("id=\"map-disk-margin\""), end = dom_.find("</section>", start);
  ASSERT_NE(start, std::string::npos);
  const std::string map = dom_.substr(start, end - start);
  EXPECT_NE(map.find("<svg"), std::string::npos);
  const std::regex cell("<path class=\"cell\" data-x=\"([^\"]+)\" data-y=\"([^\"]+)\" data-value=\"([^\"]+)\" data-points=\"1\" data-failed=\"([01])\"");
  int cells = 0, failed_cells = 0;
  for (auto it = std::sregex_iterator(map.begin(), map.end(), cell); it != std::sregex_iterator(); ++it, ++cells) {
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    const Recorded* match = nullptr;
    for (const auto& [id, r] : records)
      if (std::abs(r.airspeed_m_s - x) < 1e-9 && std::abs(r.altitude_m - y) < 1e-9) match = &r;
    ASSERT_NE(match, nullptr) << "no point at " << x << ", " << y;
    if (match->status == "analysed") {
      EXPECT_EQ((*it)[4], "0");
      EXPECT_NEAR(std::stod((*it)[3]), match->worst_alpha, 1e-9 * match->worst_alpha) << x << ", " << y;
    } else {
      EXPECT_EQ((*it)[4], "1");
      EXPECT_EQ((*it)[3], "nan");
      ++failed_cells;
    }
  }
  EXPECT_EQ(cells, 35);
  long not_analysed = 0;
  for (const auto& [id, r] : records) not_analysed += r.status != "analysed";
  ASSERT_GT(not_analysed, 0);  // 40 m/s is below the stall speed at every altitude
  EXPECT_EQ(failed_cells, not_analysed);
  EXPECT_EQ(Count(map, std::regex("class=\"failed\"")), not_analysed);
  // The table of failures, one row per point not analysed, each with its reason.
  EXPECT_EQ(Count(dom_, std::regex("<tr class=\"failure\" data-point-id=\"p[0-9]{10}\">")), not_analysed);
  for (const auto& [id, r] : records)
    if (r.status != "analysed") EXPECT_NE(dom_.find("data-point-id=\"" + id + "\""), std::string::npos) << id;
  for (const char* id : {"map-worst-loop", "map-trim-alpha", "map-trim-elevator"}) EXPECT_NE(dom_.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  // The worst-loop map names a loop in every analysed cell.
  EXPECT_EQ(Count(dom_, std::regex("data-loop=\"(bank|yaw)\"")), 35 - not_analysed);
}

TEST_F(CliStudyReport, TheScreenshotIsADrawnPageAndThePageIsReproducible) {
  const fs::path png = WorkDir() / "report.png", profile = WorkDir() / "chromium-shot";
  fs::remove(png);
  fs::remove_all(profile);
  const Output shot = RunCommand(Chromium(profile) + " --hide-scrollbars --window-size=1000,1400 --screenshot=" + png.string() +
                                 " file://" + fs::absolute(folder_ / "report.html").string());
  ASSERT_EQ(shot.code, 0) << shot.err;
  const Image img = DecodePng(ReadText(png));
  ASSERT_EQ(img.width, 1000) << "not a PNG this test decodes";
  ASSERT_EQ(img.height, 1400);
  long ink = 0;
  std::set<std::uint32_t> colours;
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint8_t* p = &img.pixels[k * static_cast<std::size_t>(img.channels)];
    colours.insert((std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2]);
    ink += (p[0] < 235 || p[1] < 235 || p[2] < 235);
  }
  EXPECT_GT(colours.size(), 30u) << "a page of maps has many colours";
  EXPECT_GT(static_cast<double>(ink) / static_cast<double>(n), 0.05) << "the page is (almost) blank";
  // The map's viridis colours are on screen: some pixel is close to its dark-purple end or its
  // blue-green middle.
  bool viridis = false;
  for (std::size_t k = 0; k < n && !viridis; ++k) {
    const std::uint8_t* p = &img.pixels[k * static_cast<std::size_t>(img.channels)];
    viridis = (std::abs(p[0] - 68) < 12 && std::abs(p[1] - 1) < 12 && std::abs(p[2] - 84) < 12) ||
              (std::abs(p[0] - 33) < 12 && std::abs(p[1] - 145) < 12 && std::abs(p[2] - 140) < 12);
  }
  EXPECT_TRUE(viridis);
  // The same records give the same page, byte for byte.
  const fs::path again = WorkDir() / "report-again.html";
  ASSERT_EQ(RunCommand(Galata() + " study report " + folder_.string() + " --output " + again.string()).code, 0);
  EXPECT_EQ(ReadText(again), ReadText(folder_ / "report.html"));
}

// The maps and the table depend on the records only, not on how they were split into files:
// the same study run as three shards into one folder draws the same page below its summary.
TEST_F(CliStudyReport, ShardedRecordsDrawTheSameMapsAndTable) {
  const fs::path sharded = WorkDir() / "report-sharded";
  fs::remove_all(sharded);
  const std::string study = (WorkDir() / "report-study.yaml").string();
  for (const char* shard : {"3/3", "1/3", "2/3"})
    ASSERT_EQ(RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + sharded.string() + " --shard " + shard).code, 0);
  ASSERT_EQ(RunCommand(Galata() + " study report " + sharded.string()).code, 0);
  const std::string one = ReadText(folder_ / "report.html"), three = ReadText(sharded / "report.html");
  const std::size_t a = one.find("<section class=\"map\""), b = three.find("<section class=\"map\"");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(one.substr(a), three.substr(b));
  EXPECT_NE(three.find("<tr><th>record files</th><td>3</td></tr>"), std::string::npos);
}

TEST(CliStudyReportInput, RefusesAFolderWithoutRecords) {
  const fs::path empty = WorkDir() / "no-records";
  fs::remove_all(empty);
  fs::create_directories(empty);
  ExpectUsageError(Galata() + " study report " + empty.string(), "holds no study record");
  EXPECT_FALSE(fs::exists(empty / "report.html"));
  ExpectUsageError(Galata() + " study report " + (WorkDir() / "no-such-folder").string(), "is not a folder");
}

}  // namespace
