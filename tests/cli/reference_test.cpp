// Golden-image checks end to end: `articula render --reference` / `--update-reference` and
// `articula compare` of two folders, on the reliability tests' arm at 160x120, with the real
// executable; the JUnit report validated by xmllint against tests/data/junit/junit.xsd, the JSON
// report read back by nlohmann::json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace fs = std::filesystem;
using namespace articula;

namespace {

fs::path freshDir(const std::string& name) { return test::freshDir("reference_test", name); }

// articula ARGS with stdout captured (stderr appended after it when `withErr`). Under
// LeakSanitizer its list of suppressions, printed at exit, would follow: turned off, as in
// test::runExecutable.
test::ShellResult run(const std::string& args, bool withErr = false) {
  return test::capture("LSAN_OPTIONS=\"${LSAN_OPTIONS:+$LSAN_OPTIONS:}print_suppressions=0\" " + test::articulaExe() + " " +
                       args + (withErr ? " 2>&1" : " 2>/dev/null"));
}

// Frames 0-5 of the arm into refs/f_####.png, as references.
fs::path references(const std::string& name) {
  const fs::path dir = freshDir(name);
  const fs::path refs = dir / "refs";
  const test::ShellResult r =
      run(test::renderArgs(dir / "unused" / "f_####.png", "0-5", "--reference " + refs.string() + " --update-reference"),
          true);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(test::listing(refs).size(), 6u);
  EXPECT_FALSE(fs::exists(dir / "unused")) << "--update-reference writes into the reference folder only";
  return refs;
}

// `render` of frames 0-5 into DIR/out/f_####.png against refs, with more options.
test::ShellResult check(const fs::path& refs, const std::string& extra = "") {
  return run(test::renderArgs(refs.parent_path() / "out" / "f_####.png", "0-5", "--reference " + refs.string() + " " + extra),
             true);
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(RenderReference, WritesNothingWhenEveryFrameMatches) {
  const fs::path refs = references("match");
  const test::ShellResult r = check(refs);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("compared 6 frames with " + refs.string() + " (pixel"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("6 alike, 0 differ"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(refs.parent_path() / "out")) << "not even the output folder";
  for (const char* metric : {"pixel", "ssim"}) {
    const test::ShellResult m = check(refs, std::string("--metric ") + metric);
    EXPECT_EQ(m.exitCode, 0) << metric << ": " << m.output;
  }
}

TEST(RenderReference, WritesExactlyTheFramesThatDifferWithTheirDiffs) {
  const fs::path refs = references("differ");
  fs::copy_file(refs / "f_0005.png", refs / "f_0002.png", fs::copy_options::overwrite_existing);
  fs::copy_file(refs / "f_0000.png", refs / "f_0004.png", fs::copy_options::overwrite_existing);
  const fs::path out = refs.parent_path() / "out";
  const fs::path report = refs.parent_path() / "report.xml";
  const test::ShellResult r = check(refs, "--metric ssim --report " + report.string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_EQ(test::listing(out), (std::vector<std::string>{"f_0002.diff.png", "f_0002.png", "f_0004.diff.png", "f_0004.png"}));
  EXPECT_NE(r.output.find("f_0002.png: differ: SSIM 0."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("; diff " + (out / "f_0002.diff.png").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4 alike, 2 differ"), std::string::npos) << r.output;
  // The frame written is the render's, which matches the reference it had before.
  EXPECT_EQ(run("compare " + (out / "f_0002.png").string() + " " + (refs / "f_0003.png").string()).exitCode, 1);

  // The JUnit report is what CI systems read, and counts the two failures.
  const test::ShellResult valid =
      test::capture("xmllint --noout --schema " + test::sourcePath("tests/data/junit/junit.xsd").string() + " " +
                    report.string() + " 2>&1");
  EXPECT_EQ(valid.exitCode, 0) << valid.output;
  std::ifstream in(report);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("<testsuite name=\"render reliability_arm\" tests=\"6\" failures=\"2\" errors=\"0\""), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase name=\"f_0002.png\""), std::string::npos);
  EXPECT_NE(xml.find("diff " + (out / "f_0004.diff.png").string()), std::string::npos) << xml;
  const test::ShellResult failures = test::capture("xmllint --xpath 'count(//testcase[failure])' " + report.string());
  EXPECT_EQ(failures.output, "2\n");
}

TEST(RenderReference, AnAlternativeThatMatchesPassesAndTheReportSaysWhich) {
  const fs::path refs = references("alternative");
  fs::rename(refs / "f_0003.png", refs / "f_0003.alt2.png");
  fs::copy_file(refs / "f_0000.png", refs / "f_0003.png");       // the frame's own name: wrong
  fs::copy_file(refs / "f_0001.png", refs / "f_0003.alt1.png");  // another wrong one
  const fs::path report = refs.parent_path() / "report.json";
  const test::ShellResult r = check(refs, "--report " + report.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("f_0003.png: alike (f_0003.alt2.png): identical"), std::string::npos) << r.output;
  const nlohmann::json j = readJson(report);
  EXPECT_EQ(j["summary"]["alike"], 6);
  EXPECT_EQ(j["frames"][3]["name"], "f_0003.png");
  EXPECT_EQ(j["frames"][3]["reference"], (refs / "f_0003.alt2.png").string());
  EXPECT_EQ(j["frames"][3]["tried"].size(), 3u);
  EXPECT_FALSE(fs::exists(refs.parent_path() / "out"));

  // With no alternative left that matches, the frame differs.
  fs::remove(refs / "f_0003.alt2.png");
  EXPECT_EQ(check(refs).exitCode, 1);
}

TEST(RenderReference, AMissingReferenceIsExitTwoBeforeAnythingIsRendered) {
  const fs::path refs = references("missing");
  fs::remove(refs / "f_0004.png");
  const test::ShellResult r = check(refs);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_EQ(r.output, "articula: error: --reference " + refs.string() +
                          ": 1 of 6 frames have no reference (--update-reference writes them):\n  " +
                          (refs / "f_0004.png").string() + "\n");
  EXPECT_FALSE(fs::exists(refs.parent_path() / "out"));
}

TEST(RenderReference, EachShardComparesItsOwnFrames) {
  const fs::path refs = references("shards");
  fs::copy_file(refs / "f_0000.png", refs / "f_0004.png", fs::copy_options::overwrite_existing);
  fs::remove(refs / "f_0005.png");  // shard 0/2 (frames 0-2) needs no frame of shard 1
  const test::ShellResult first = check(refs, "--shard 0/2");
  EXPECT_EQ(first.exitCode, 0) << first.output;
  EXPECT_NE(first.output.find("compared 3 frames"), std::string::npos) << first.output;
  EXPECT_EQ(check(refs, "--shard 1/2").exitCode, 2);  // frame 5's reference is missing
  fs::copy_file(refs / "f_0003.png", refs / "f_0005.png");
  const test::ShellResult second = check(refs, "--shard 1/2");
  EXPECT_EQ(second.exitCode, 1) << second.output;
  EXPECT_EQ(test::listing(refs.parent_path() / "out"),
            (std::vector<std::string>{"f_0004.diff.png", "f_0004.png", "f_0005.diff.png", "f_0005.png"}));
}

TEST(RenderReference, UpdateReferenceReplacesOnlyTheFramesRendered) {
  const fs::path refs = references("update");
  fs::copy_file(refs / "f_0000.png", refs / "f_0002.png", fs::copy_options::overwrite_existing);
  fs::copy_file(refs / "f_0000.png", refs / "f_0002.alt1.png");
  EXPECT_EQ(check(refs).exitCode, 1);  // neither f_0002.png nor its alternative is frame 2
  const test::ShellResult r =
      run(test::renderArgs(refs.parent_path() / "o" / "f_####.png", "2", "--reference " + refs.string() + " --update-reference"),
          true);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(refs / "f_0002.alt1.png"));
  EXPECT_EQ(check(refs).exitCode, 0);
}

// References live in version control: one whose pixels are already the frame's is not rewritten
// (its bytes would change with the render's stamp alone), one that differs is.
TEST(RenderReference, UpdateReferenceKeepsAReferenceWhosePixelsMatch) {
  const fs::path refs = references("unchanged");
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string kept = bytes(refs / "f_0001.png");
  // A smaller PNG level gives other bytes for the same pixels: the file must stay as it was.
  fs::copy_file(refs / "f_0000.png", refs / "f_0003.png", fs::copy_options::overwrite_existing);
  const test::ShellResult r = run(
      test::renderArgs(refs.parent_path() / "o" / "f_####.png", "1,3", "--png-level 1 --reference " + refs.string() + " --update-reference"),
      true);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(bytes(refs / "f_0001.png"), kept) << "a reference with the frame's pixels was rewritten";
  EXPECT_NE(bytes(refs / "f_0003.png"), bytes(refs / "f_0000.png")) << "a reference that differs must be written";
  EXPECT_EQ(check(refs).exitCode, 0);
}

TEST(Compare, TwoFoldersFrameByFrame) {
  const fs::path refs = references("folders");
  const fs::path dir = refs.parent_path();
  const fs::path actual = dir / "actual";
  // Another encoding of the same frames (level 0): alike by every metric.
  const test::ShellResult rendered = run(test::renderArgs(actual / "f_####.png", "0-5", "--png-level 0"), true);
  ASSERT_EQ(rendered.exitCode, 0) << rendered.output;
  ASSERT_EQ(test::listing(actual).size(), 6u);
  for (const char* metric : {"pixel", "ssim"}) {
    const test::ShellResult r = run("compare " + refs.string() + " " + actual.string() + " --metric " + metric);
    EXPECT_EQ(r.exitCode, 0) << metric << ": " << r.output;
    EXPECT_EQ(r.output.substr(r.output.find("): ")), "): 6 alike, 0 differ\n");
  }
  // One differs, one is only in the actual folder, one only in the reference folder.
  fs::copy_file(actual / "f_0000.png", actual / "f_0001.png", fs::copy_options::overwrite_existing);
  fs::copy_file(actual / "f_0000.png", actual / "extra.png");
  fs::create_directories(refs / "sub");
  fs::copy_file(refs / "f_0000.png", refs / "sub" / "f_0000.png");
  const fs::path diffs = dir / "diffs";
  const fs::path report = dir / "report.xml";
  const test::ShellResult r = run("compare " + refs.string() + " " + actual.string() + " --diff " + diffs.string() +
                                  " --report " + report.string(), true);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("f_0001.png: differ: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("5 alike, 1 differ, 1 without a reference, 1 without a frame"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((refs / "extra.png").string() + ": error: no reference for " + (actual / "extra.png").string()),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find((actual / "sub" / "f_0000.png").string() + ": error: no frame to hold against the reference"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(test::listing(diffs), std::vector<std::string>{"f_0001.diff.png"});
  const test::ShellResult valid =
      test::capture("xmllint --noout --schema " + test::sourcePath("tests/data/junit/junit.xsd").string() + " " +
                    report.string() + " 2>&1");
  EXPECT_EQ(valid.exitCode, 0) << valid.output;
  EXPECT_EQ(test::capture("xmllint --xpath 'string(/testsuites/@failures)' " + report.string()).output, "1\n");
  EXPECT_EQ(test::capture("xmllint --xpath 'string(/testsuites/@errors)' " + report.string()).output, "2\n");
  EXPECT_EQ(test::capture("xmllint --xpath 'string(/testsuites/@tests)' " + report.string()).output, "8\n");

  // Without the frames on one side only, a differing frame is exit 1.
  fs::remove(actual / "extra.png");
  fs::remove_all(refs / "sub");
  EXPECT_EQ(run("compare " + refs.string() + " " + actual.string()).exitCode, 1);
}

}  // namespace

namespace {

// Alpha: each metric sees a transparent background's frames as they are (docs/cli.md, "Alpha"):
// the RGBA frames match their own references, and differ from the opaque render of the same frames.
TEST(RenderReference, TransparentFramesAreComparedWithTheirAlpha) {
  const fs::path dir = freshDir("alpha");
  const fs::path transparent = dir / "transparent", opaque = dir / "opaque";
  for (const auto& [refs, extra] : {std::pair{transparent, "--background transparent"}, std::pair{opaque, ""}}) {
    const test::ShellResult r = run(
        test::renderArgs(dir / "o" / "f_####.png", "0-5", "--reference " + refs.string() + " --update-reference " + extra), true);
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  for (const char* metric : {"pixel", "ssim"}) {
    const std::string args = std::string("--background transparent --metric ") + metric;
    EXPECT_EQ(check(transparent, args).exitCode, 0) << metric;
    const test::ShellResult r = check(opaque, args);
    EXPECT_EQ(r.exitCode, 1) << metric << ": " << r.output;
    EXPECT_NE(r.output.find("0 alike, 6 differ"), std::string::npos) << metric << ": " << r.output;
    fs::remove_all(dir / "out");
  }
}

}  // namespace
