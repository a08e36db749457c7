// The scene loader: the figure part as the issue's contract writes it, JSON, units, the
// animation part, and located errors checked in full.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <cmath>
#include <numbers>
#include <string>

#include "common/error.hpp"
#include "kinematics/figure.hpp"
#include "kinematics/state_vector.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace articula::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The figure example of the kinematics issue, verbatim.
constexpr const char* kContractExample = R"(articula: 1
units: {length: m, angle: deg}      # defaults; angle may be rad
figure:
  dh_convention: modified           # or standard; required as soon as a joint uses dh
  links:
    - name: base                    # the first link is the root; no joint
    - name: link1                   # parent omitted: the link declared just before
      joint: {type: revolute, dh: {a: 0, alpha: 0, d: 0, theta: 0}, limits: [-160, 160]}
    - name: link2
      joint: {type: prismatic, dh: {a: 0.1, alpha: -90, d: 0.2, theta: 0}}
    - name: hand
      parent: link1                 # branches are allowed
      joint:
        type: revolute
        axis: [0, 0, 1]
        outer_frame: {origin: [0.3, 0, 0], axes: [[1,0,0],[0,1,0],[0,0,1]]}
        inner_frame: {origin: [-0.05, 0, 0]}
  end_effector: {link: link2, tool: {origin: [0, 0, 0.1]}}
)";

std::string errorsOf(std::string_view text, const std::string& name = "scene.yaml") {
  try {
    parseScene(text, name);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

std::vector<Eigen::Isometry3d> poses(const Scene& s, std::vector<double> q) {
  std::vector<Eigen::Isometry3d> X(static_cast<std::size_t>(s.figure.linkCount()), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = s.rootPosition;
  X_WR.linear() = kinematics::rpyRotation(s.rootRpy[0], s.rootRpy[1], s.rootRpy[2]);
  kinematics::forwardKinematics(s.figure, X_WR, q, X);
  return X;
}

// A scene's text is limited before yaml-cpp builds its node tree, which takes over 100 times the
// text (issue 19 item 12: a 4.8 MB scene took 746 MB): 4 MiB, or ARTICULA_MAX_SCENE_BYTES.
TEST(SceneLoader, ASceneOverTheSizeLimitIsRefusedBeforeItIsParsed) {
  const std::string scene = "articula: 1\nfigure:\n  links: [{name: base}]\n";  // 44 bytes
  const std::string padded = scene + "#" + std::string((std::size_t{4} << 20) - scene.size() - 1, 'x');
  EXPECT_NO_THROW(parseScene(padded, "four_mib.yaml"));
  try {
    parseScene(padded + "x", "over.yaml");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "over.yaml: error: the scene file is 4194305 bytes, over the limit of 4194304 (ARTICULA_MAX_SCENE_BYTES "
              "raises it, up to 1073741824)\n"
              "over.yaml: note: a scene's YAML takes over 100 times its size in memory to parse; a recorded motion "
              "belongs in a trajectory file ('animation.trajectory', CSV or JSON)\n");
  }
  ::setenv("ARTICULA_MAX_SCENE_BYTES", "44", 1);
  EXPECT_NO_THROW(parseScene(scene, "small.yaml"));
  EXPECT_THROW(parseScene(scene + "\n", "small.yaml"), SceneError);
  ::setenv("ARTICULA_MAX_SCENE_BYTES", "4MiB", 1);
  try {
    parseScene(scene, "small.yaml");
    FAIL() << "no InputError";
  } catch (const SceneError&) {
    FAIL() << "the variable is not the scene's error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "ARTICULA_MAX_SCENE_BYTES='4MiB' is not a number of bytes from 1 to 1073741824");
  }
  ::unsetenv("ARTICULA_MAX_SCENE_BYTES");
}

// Keys closer than 1e-9 s are refused (the bad corpus), but a Bezier handle may be as short as
// it likes: its curve stays finite.
TEST(SceneLoader, ABezierHandleOf1e300SecondsLoadsAndSamplesFinite) {
  const Scene scene = parseScene(R"(articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, axis: [0, 0, 1]}
animation:
  channels:
    - joint: arm
      interpolation: bezier
      keys:
        - {t: 0, v: 0, out: [1e-300, 1e9]}
        - {t: 1, v: 10}
)",
                                 "short_handle.yaml");
  std::vector<double> q(1);
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  for (const double t : {0.0, 1e-300, 1e-9, 0.5, 1.0}) {
    scene.sample(t, q, X_WR);
    EXPECT_TRUE(std::isfinite(q[0])) << "t = " << t;
  }
}

TEST(SceneLoader, LoadsTheContractExample) {
  const Scene s = parseScene(kContractExample, "contract.yaml");
  ASSERT_EQ(s.figure.linkCount(), 4);
  EXPECT_EQ(s.figure.dof(), 3);
  EXPECT_EQ(s.figure.name(0), "base");
  EXPECT_EQ(s.figure.parent(s.figure.findLink("hand")), s.figure.findLink("link1"));
  EXPECT_EQ(s.figure.parent(s.figure.findLink("link2")), s.figure.findLink("link1"));
  EXPECT_EQ(s.figure.name(s.endEffectorLink), "link2");
  EXPECT_NEAR(s.X_LT.translation().z(), 0.1, 1e-15);
  const auto& limits = s.figure.limits(s.figure.findLink("link1"));
  ASSERT_TRUE(limits.has_value());
  EXPECT_NEAR(limits->lower, -160 * kDeg, 1e-15);
  EXPECT_EQ(s.figure.joint(s.figure.findLink("link2")).type, kinematics::JointType::Prismatic);

  // link2 at q = 0: Rx(-90) Tx(0.1) Tz(0.2), so its origin is 0.1 along x and 0.2 along the
  // rotated z, which Rx(-90) turns into +y.
  const auto X = poses(s, {0, 0, 0});
  const Eigen::Vector3d p2 = X[static_cast<std::size_t>(s.figure.findLink("link2"))].translation();
  EXPECT_NEAR(p2.x(), 0.1, 1e-12);
  EXPECT_NEAR(p2.y(), 0.2, 1e-12);
  EXPECT_NEAR(p2.z(), 0.0, 1e-12);
  // hand: outer frame 0.3 along x of link1, inner frame origin -0.05 in the hand: the hand's
  // body frame is 0.35 along x.
  const Eigen::Vector3d ph = X[static_cast<std::size_t>(s.figure.findLink("hand"))].translation();
  EXPECT_NEAR(ph.x(), 0.35, 1e-12);
  // Turning link1 by 90 degrees carries the hand to +y.
  const auto Y = poses(s, {90 * kDeg, 0, 0});
  EXPECT_NEAR(Y[static_cast<std::size_t>(s.figure.findLink("hand"))].translation().y(), 0.35, 1e-12);
}

TEST(SceneLoader, JsonIsValidYaml) {
  const char* json = R"({"articula": 1, "units": {"angle": "deg"}, "figure": {"dh_convention": "standard", "links": [
      {"name": "base"},
      {"name": "l1", "joint": {"type": "revolute", "dh": {"a": 0.5, "alpha": 0, "d": 0, "theta": 0}}},
      {"name": "l2", "joint": {"type": "revolute", "dh": {"a": 0.25, "alpha": 0, "d": 0, "theta": 0}}}]}})";
  const Scene s = parseScene(json, "arm.json");
  ASSERT_EQ(s.figure.dof(), 2);
  const auto X = poses(s, {90 * kDeg, -90 * kDeg});  // planar 2R: (0, 0.5) + (0.25, 0)
  EXPECT_NEAR(X[2].translation().x(), 0.25, 1e-12);
  EXPECT_NEAR(X[2].translation().y(), 0.5, 1e-12);
}

TEST(SceneLoader, ConvertsUnits) {
  const char* text = R"(articula: 1
units: {length: mm, angle: rad}
figure:
  links:
    - name: base
    - name: slider
      joint: {type: prismatic, axis: [1, 0, 0], outer_frame: {origin: [100, 0, 0], rpy: [0, 0, 1.5707963267948966]}, limits: [0, 500]}
)";
  const Scene s = parseScene(text, "units.yaml");
  EXPECT_NEAR(s.figure.limits(1)->upper, 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(s.jointUnitScale[0], 0.001);
  const auto X = poses(s, {0.2});  // 200 mm along the outer frame's x, which points along world y
  EXPECT_NEAR(X[1].translation().x(), 0.1, 1e-12);
  EXPECT_NEAR(X[1].translation().y(), 0.2, 1e-12);
}

TEST(SceneLoader, ReportsAnUnknownParentWithASuggestion) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
    - name: forearm
      joint: {type: fixed}
    - name: hand
      parent: forarm
      joint: {type: fixed}
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  EXPECT_EQ(errorsOf(text),
            "scene.yaml:8:15: error: unknown parent link 'forarm' of link 'hand' (did you mean 'forearm'?)\n"
            " 8 |       parent: forarm\n"
            "   |               ^\n");
}

TEST(SceneLoader, ReportsUnknownKeysAndCollectsEveryError) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
    - name: a
      joint: {type: revolute, axis: [0, 0, 2]}
    - name: b
      jiont: {type: fixed}
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  EXPECT_EQ(errorsOf(text),
            "scene.yaml:8:7: error: unknown key 'jiont' in link 3 (did you mean 'joint'?)\n"
            " 8 |       jiont: {type: fixed}\n"
            "   |       ^\n");
}

TEST(SceneLoader, RequiresADhConvention) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
    - name: a
      joint: {type: revolute, dh: {a: 1}}
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  EXPECT_EQ(errorsOf(text),
            "scene.yaml:6:35: error: the joint of link 'a' uses 'dh' but the figure names no DH convention\n"
            " 6 |       joint: {type: revolute, dh: {a: 1}}\n"
            "   |                                   ^\n"
            "scene.yaml: note: add 'dh_convention: modified' (Craig, as in the lecture) or 'dh_convention: standard' "
            "(distal, as in Universal Robots' tables) to 'figure'\n");
}

TEST(SceneLoader, RejectsNonOrthonormalAxes) {
  const char* text = R"(articula: 1
figure:
  root: {axes: [[1, 0, 0], [0.6, 0.8, 0], [0, 0, 1]]}
  links: [{name: base}]
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  const std::string e = errorsOf(text);
  EXPECT_NE(e.find("scene.yaml:3:16: error: 'figure.root' axes are not orthogonal (i.j = 0.6"), std::string::npos) << e;
}

TEST(SceneLoader, RejectsNaNAnywhere) {
  const char* text = "articula: 1\nfigure:\n  root: {origin: [0, .nan, 0]}\n  links: [{name: base}]\n";
  EXPECT_EQ(errorsOf(text),
            "scene.yaml:3:22: error: 'figure.root' origin must be a finite number, not .nan\n"
            " 3 |   root: {origin: [0, .nan, 0]}\n"
            "   |                      ^\n");
}

TEST(SceneLoader, ReportsYamlSyntaxErrorsWithTheirLocation) {
  // yaml-cpp gives up at the end of the file; the message points at the bracket left open.
  EXPECT_EQ(errorsOf("articula: 1\nfigure: {links: [\n"),
            "scene.yaml:2:17: error: YAML syntax error: this '[' is never closed by a ']'\n"
            " 2 | figure: {links: [\n"
            "   |                 ^\n");
}

TEST(SceneLoader, ReportsACycleOfParents) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
    - {name: a, parent: b, joint: {type: fixed}}
    - {name: b, parent: a, joint: {type: fixed}}
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  const std::string e = errorsOf(text);
  EXPECT_NE(e.find("scene.yaml:5:25: error: link 'a' is part of a cycle of parents"), std::string::npos) << e;
}

TEST(SceneLoader, ExpandsKeyframesIntoChannels) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
    - {name: a, joint: {type: revolute, axis: [0, 0, 1]}}
    - {name: b, joint: {type: revolute, axis: [0, 0, 1]}}
animation:
  fps: 10
  interpolation: linear
  keyframes:
    - {t: 0, pose: {a: 0, b: 10}}
    - {t: 2, pose: {a: 90}}
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  const Scene s = parseScene(text, "kf.yaml");
  ASSERT_EQ(s.channels.size(), 2u);
  EXPECT_EQ(s.frameCount(), 21);
  std::vector<double> q(2);
  Eigen::Isometry3d X_WR;
  s.sample(1.0, q, X_WR);
  EXPECT_NEAR(q[0], 45 * kDeg, 1e-12);
  EXPECT_NEAR(q[1], 10 * kDeg, 1e-12);
}

TEST(SceneLoader, SamplesJointsAndTheRootThroughTheClip) {
  const char* text = R"(articula: 1
figure:
  root: {origin: [0, 0, 0.5]}
  links:
    - name: base
    - {name: a, joint: {type: revolute, axis: [0, 0, 1]}}
    - {name: b, joint: {type: prismatic, axis: [1, 0, 0]}}
animation:
  interpolation: linear
  channels:
    - {root: position.x, keys: [[0, 0], [2, 1]]}
    - {joint: b, keys: [[0, 0], [2, 0.4]]}
    - {root: rotation.phi_z, keys: [[0, 0], [2, 90]]}
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  const Scene s = parseScene(text, "clip.yaml");
  // One clip track per channel, in the file's order; root targets follow the joint variables.
  ASSERT_EQ(s.channels.size(), 3u);
  ASSERT_EQ(s.clip.tracks().size(), 3u);
  EXPECT_EQ(s.channels[0].name, "root.position.x");
  EXPECT_EQ(s.clip.tracks()[0].target, s.figure.dof() + 0);
  EXPECT_EQ(s.clip.tracks()[1].target, 1);
  EXPECT_EQ(s.clip.tracks()[2].target, s.figure.dof() + 5);
  std::vector<double> q(2, -1.0);
  Eigen::Isometry3d X_WR;
  s.sample(1.0, q, X_WR);
  EXPECT_EQ(q[0], 0.0);  // unkeyed
  EXPECT_EQ(q[1], s.clip.tracks()[1].channel.sample(1.0));
  EXPECT_NEAR(X_WR.translation().x(), 0.5, 1e-12);
  EXPECT_EQ(X_WR.translation().z(), 0.5);  // the root's placement where no channel drives it
  EXPECT_TRUE(X_WR.linear().isApprox(kinematics::rpyRotation(0, 0, 45 * kDeg), 1e-12));
}

TEST(SceneLoader, RejectsAJointKeyedBothWays) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
    - {name: a, joint: {type: revolute, axis: [0, 0, 1]}}
animation:
  channels:
    - {joint: a, keys: [[0, 0], [1, 1]]}
  keyframes:
    - {t: 0, pose: {a: 0}}
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  EXPECT_EQ(errorsOf(text),
            "scene.yaml:10:21: error: a is keyed both in 'channels' and in 'keyframes'\n"
            " 10 |     - {t: 0, pose: {a: 0}}\n"
            "    |                     ^\n"
            "scene.yaml: note: its channel is at line 8; key a joint one way only\n");
}

TEST(SceneLoader, RejectsKeysOutOfOrderAndOutsideLimits) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
    - {name: a, joint: {type: revolute, axis: [0, 0, 1], limits: [-90, 90]}}
animation:
  channels:
    - joint: a
      keys: [[0, 0], [1, 100], [1, 0]]
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  EXPECT_EQ(errorsOf(text),
            "scene.yaml:9:32: error: key times of a must increase: t = 1 repeats t = 1\n"
            " 9 |       keys: [[0, 0], [1, 100], [1, 0]]\n"
            "   |                                ^\n"
            "scene.yaml: note: the previous key is at line 9\n"
            "scene.yaml:9:26: error: key value 100 of a is outside its joint limits [-90, 90]\n"
            " 9 |       keys: [[0, 0], [1, 100], [1, 0]]\n"
            "   |                          ^\n");
}

TEST(SceneLoader, KeepsMeshPathsInsideTheScenesFolder) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
      meshes: [{file: ../../etc/passwd}]
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  const std::string e = errorsOf(text, test::sourcePath("scenes/x.yaml").string());
  EXPECT_NE(e.find("x.yaml:5:23: error: mesh file '../../etc/passwd' is outside the scene's folder"), std::string::npos) << e;
  EXPECT_NE(e.find("note: scenes may read files only under their own folder; to allow another, pass --allow-path"),
            std::string::npos) << e;
}

TEST(SceneLoader, PlacesACylinderBetweenTwoPoints) {
  const char* text = R"(articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: cylinder, radius: 0.1, from: [0, 0, 0], to: [1, 0, 0]}]
units: {angle: deg}  # last, so that the lines above keep their numbers
)";
  const Scene s = parseScene(text, "c.yaml");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_NEAR(s.meshes[0].length, 1.0, 1e-15);
  const Eigen::Vector3d axis = s.meshes[0].attachment.X_LM.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(axis.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.meshes[0].attachment.X_LM.translation().x(), 0.5, 1e-15);
}

}  // namespace
}  // namespace articula::scene
