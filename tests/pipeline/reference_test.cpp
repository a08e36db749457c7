// The reference-frame rules of pipeline/reference.hpp: which names are alternatives, in which
// order a frame's references are tried, and what the reports say, on files written here.
#include "pipeline/reference.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "io/png.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace fs = std::filesystem;
using namespace articula;

namespace {

image::Image flat(std::uint8_t level) {
  image::Image im(16, 16);
  for (std::size_t i = 0; i < im.rgba.size(); ++i) im.rgba[i] = i % 4 == 3 ? 255 : level;
  return im;
}

TEST(Reference, AlternativesAreStemDotAltNumber) {
  EXPECT_EQ(pipeline::alternativeOf("frame_0042.alt1.png"), "frame_0042.png");
  EXPECT_EQ(pipeline::alternativeOf("frame_0042.alt12.png"), "frame_0042.png");
  EXPECT_EQ(pipeline::alternativeOf("a.b.alt3.png"), "a.b.png");
  for (const char* no : {"frame_0042.png", "frame_0042.alt0.png", "frame_0042.alt.png", "frame_0042.altx.png",
                         "frame_0042.alt01.png", ".alt1.png", "frame_0042.alt1"})
    EXPECT_FALSE(pipeline::alternativeOf(no)) << no;
}

TEST(Reference, TheFramesOwnNameComesFirstThenTheAlternativesByNumber) {
  const fs::path dir = test::freshDir("pipeline_reference", "order");
  for (const char* name : {"f_0001.png", "f_0001.alt10.png", "f_0001.alt2.png", "f_0001.alt1.png", "f_00012.png",
                           "f_0001.diff.png", "f_0002.alt1.png"})
    io::writePng(flat(1), dir / name);
  EXPECT_EQ(pipeline::referencesOf(dir, "f_0001.png"),
            (std::vector<fs::path>{dir / "f_0001.png", dir / "f_0001.alt1.png", dir / "f_0001.alt2.png", dir / "f_0001.alt10.png"}));
  EXPECT_EQ(pipeline::referencesOf(dir, "f_0002.png"), std::vector<fs::path>{dir / "f_0002.alt1.png"});
  EXPECT_TRUE(pipeline::referencesOf(dir, "f_0003.png").empty());
  EXPECT_TRUE(pipeline::referencesOf(dir / "none", "f_0001.png").empty());
}

TEST(Reference, TheFirstAlikeReferenceMatchesElseTheClosestIsReported) {
  const fs::path dir = test::freshDir("pipeline_reference", "check");
  io::writePng(flat(10), dir / "f.png");
  io::writePng(flat(100), dir / "f.alt1.png");
  io::writePng(flat(50), dir / "f.alt2.png");
  const std::vector<fs::path> refs = pipeline::referencesOf(dir, "f.png");
  image::MetricOptions options;
  options.metric = image::Metric::Ssim;

  const pipeline::FrameCheck match = pipeline::checkImage("f.png", flat(100), refs, options);
  EXPECT_EQ(match.status, pipeline::FrameStatus::Alike);
  EXPECT_EQ(match.reference, dir / "f.alt1.png");
  EXPECT_EQ(match.tried.size(), 2u);  // stops at the match
  EXPECT_EQ(pipeline::describe(match, dir), "f.png: alike (f.alt1.png): identical (SSIM 1)");

  const pipeline::FrameCheck miss = pipeline::checkImage("f.png", flat(60), refs, options);
  EXPECT_EQ(miss.status, pipeline::FrameStatus::Differ);
  EXPECT_EQ(miss.reference, dir / "f.alt2.png");  // 50 is closest to 60
  EXPECT_EQ(miss.tried.size(), 3u);

  EXPECT_EQ(pipeline::checkImage("f.png", flat(60), {}, options).status, pipeline::FrameStatus::MissingReference);
}

TEST(Reference, ReportsEscapeNamesAndCountEachStatus) {
  pipeline::FrameCheck differ;
  differ.name = "a&b<\"c\">.png";
  differ.status = pipeline::FrameStatus::Differ;
  differ.reference = "r/a.png";
  differ.tried = {{"r/a.png", {.sameSize = true, .alike = false, .score = 0.5, .line = "differ: SSIM 0.5 <bad>"}}};
  pipeline::FrameCheck missing;
  missing.name = "m.png";
  missing.status = pipeline::FrameStatus::MissingActual;
  pipeline::FrameCheck alike;
  alike.name = "ok.png";
  alike.status = pipeline::FrameStatus::Alike;
  const pipeline::ReportHeader header{.suite = "suite & co", .reference = "r", .actual = "a", .options = {}};
  const std::vector<pipeline::FrameCheck> checks{differ, missing, alike};

  const std::string xml = pipeline::reportText(pipeline::ReportFormat::JUnit, header, checks);
  EXPECT_NE(xml.find("<testsuites name=\"articula\" tests=\"3\" failures=\"1\" errors=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"a&amp;b&lt;&quot;c&quot;&gt;.png\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("message=\"differ: SSIM 0.5 &lt;bad&gt;\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<error type=\"missing-actual\""), std::string::npos) << xml;

  const nlohmann::json j = nlohmann::json::parse(pipeline::reportText(pipeline::ReportFormat::Json, header, checks));
  EXPECT_EQ(j["suite"], "suite & co");
  EXPECT_EQ(j["frames"][0]["name"], differ.name);
  EXPECT_EQ(j["frames"][0]["score"], 0.5);
  EXPECT_EQ(j["frames"][1]["status"], "missing actual");
  EXPECT_EQ(j["summary"]["differ"], 1);
  EXPECT_EQ(j["summary"]["missing_actual"], 1);
  EXPECT_EQ(j["threshold"]["levels"], 3);

  EXPECT_EQ(pipeline::reportFormat("x/REPORT.XML"), pipeline::ReportFormat::JUnit);
  EXPECT_EQ(pipeline::reportFormat("r.json"), pipeline::ReportFormat::Json);
  EXPECT_THROW(pipeline::reportFormat("r.txt"), InputError);
}

}  // namespace
