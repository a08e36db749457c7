#pragma once
// A loaded, validated scene: the figure, its animation, the meshes on its links and the camera.
// Pure data once loaded: sampling a frame is a pure function of the scene and the time.
// Units inside: metres and radians (the loader converts the file's units).
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "animation/clip.hpp"
#include "animation/rotation_track.hpp"
#include "animation/timing.hpp"
#include "geometry/camera.hpp"
#include "geometry/mesh.hpp"
#include "kinematics/figure.hpp"
#include "scene/diagnostics.hpp"

namespace articula::scene {

// One mesh entry of a link: what to draw (a file loaded later by the io module, or a built-in
// shape that needs no file), where the entry is, and how it is attached to its link.
struct MeshSpec {
  enum class Kind { File, Box, Cylinder, Sphere, Capsule };
  Kind kind = Kind::File;
  std::filesystem::path file;  // Kind::File: absolute, resolved against the scene's folder
  // Kind::File: the path as the file wrote it (relative, package://, file://), so that a scene
  // written from this one (articula import) can name the file the same way.
  std::string reference;
  SourceLocation where;        // the mesh entry, for errors found when loading the file
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // box edge lengths, m
  double radius = 0.05;                            // cylinder, sphere, capsule, m
  double length = 0.1;                             // cylinder, capsule (straight part), m
  // The link, the placement (X_LM maps file or shape coordinates into the link frame, in metres,
  // with the file's unit and scale folded in) and the colour.
  geometry::MeshAttachment attachment;
};

// The built-in shapes as a mesh's 'shape' names them.
struct ShapeName {
  std::string_view name;
  MeshSpec::Kind kind;
};
inline constexpr std::array kShapes = {
    ShapeName{"box", MeshSpec::Kind::Box}, ShapeName{"cylinder", MeshSpec::Kind::Cylinder},
    ShapeName{"sphere", MeshSpec::Kind::Sphere}, ShapeName{"capsule", MeshSpec::Kind::Capsule}};

// What a channel drives.
struct ChannelTarget {
  enum class Kind { Joint, RootPosition, RootAngle };
  Kind kind = Kind::Joint;
  int index = 0;  // joint variable index; or 0..2 for x, y, z / psi_x, theta_y, phi_z
};

// The root's six coordinates as a channel's 'root' names them (after "root." in keyframes).
struct RootComponentName {
  std::string_view name;
  ChannelTarget target;
};
inline constexpr std::array kRootComponents = {
    RootComponentName{"position.x", {ChannelTarget::Kind::RootPosition, 0}},
    RootComponentName{"position.y", {ChannelTarget::Kind::RootPosition, 1}},
    RootComponentName{"position.z", {ChannelTarget::Kind::RootPosition, 2}},
    RootComponentName{"rotation.psi_x", {ChannelTarget::Kind::RootAngle, 0}},
    RootComponentName{"rotation.theta_y", {ChannelTarget::Kind::RootAngle, 1}},
    RootComponentName{"rotation.phi_z", {ChannelTarget::Kind::RootAngle, 2}}};

// What one track of the scene's clip drives, and how the scene names it.
struct AnimatedChannel {
  ChannelTarget target;
  std::string name;  // as the scene names it: the joint's name (Figure::jointName), or "root.position.x"
};

// What a camera's keys drive: each is one scalar channel of CameraSpec::keys (its target number).
// Metres and radians.
enum class CameraValue : int {
  PositionX, PositionY, PositionZ,  // a fixed camera's position
  TargetX, TargetY, TargetZ,        // what a fixed or orbiting camera looks at
  Fov,                              // the vertical field of view (perspective)
  Roll,                             // a turn about the view direction, after 'up'
  Azimuth, Elevation, Distance,     // an orbit's
};
inline constexpr int kCameraValueCount = 11;

// One camera of the scene: where it is at each time. Pure data; pipeline::CameraRig turns it into
// a geometry::Camera per frame (the automatic kinds need the figure's framing, a link camera the
// link's pose).
struct CameraSpec {
  enum class Kind {
    Automatic,  // frames the figure over the whole clip from a three-quarter view
    Fixed,      // position, target, up (any of them keyed)
    Orbit,      // circles a target: azimuth, elevation and distance (any keyed or ranged)
    Link,       // rides on a link: the camera frame C placed by X_LC on it
  };
  std::string name = "default";  // 'cameras' keys; "default" for a scene's one 'camera'
  Kind kind = Kind::Automatic;
  // Every kind's lens: projection, fovYDegrees, orthoHeight. Fixed: also position, target, up.
  geometry::Camera view;
  double roll = 0;  // radians about the view direction (right-handed), after 'up'
  // Automatic: framed once over the clip around the root, then carried with the root's position
  // (a walker that travels stays in the picture).
  bool follow = false;
  // Orbit: the centre (nullopt: the automatic camera's target) and the distance (nullopt: the
  // least at which the figure over the whole clip fits at every azimuth). Angles in radians:
  // azimuth from +x towards +y about the world's z, elevation above the xy plane.
  std::optional<Eigen::Vector3d> orbitTarget;
  std::optional<double> orbitDistance;
  double azimuth = -50.0 * 0.017453292519943295, elevation = 25.0 * 0.017453292519943295;
  // Link: the link and the camera frame on it, OpenCV's convention (x right, y down, z forward:
  // the camera looks along C's +z), as a ROS optical frame.
  int link = -1;
  Eigen::Isometry3d X_LC = Eigen::Isometry3d::Identity();
  // Keyed values: track targets are CameraValue numbers; a value not keyed keeps the fields above.
  animation::Clip keys;
  bool keyed(CameraValue value) const;
};

struct Scene {
  std::filesystem::path file;  // as given
  std::string name;            // the file's stem, for default output folders
  // FNV-1a (64 bits) of the file's text: tells one version of the scene from another (the render
  // stamp), without keeping the text.
  std::uint64_t textFingerprint = 0;

  kinematics::Figure figure;
  Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();  // root placement in the world
  Eigen::Vector3d rootRpy = Eigen::Vector3d::Zero();       // psi_x, theta_y, phi_z
  int endEffectorLink = 0;
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();  // the tool frame on that link

  // The file's units: a value in the file times the scale is in metres or radians.
  std::string lengthUnit = "m", angleUnit = "deg";
  double lengthScale = 1.0, angleScale = 0.017453292519943295;

  // The scene's joint units per joint variable: multiply a value in the file's units by this to
  // get metres or radians (for --joints, which takes the scene's units).
  std::vector<double> jointUnitScale;
  // Per joint variable: written 'type: continuous' (a revolute joint without limits), which a
  // sweep turns through one full turn.
  std::vector<bool> continuousJoint;

  animation::Timing timing;
  // The times at which the automatic camera cuts to a new framing, ascending, inside the clip: it
  // frames each stretch between cuts (a shot) on its own, so a joint sweep shows each joint's turn
  // as large as it can be. Empty: one shot, the whole clip (every scene file's clip).
  std::vector<double> shotStarts;
  // The scalar channels. The clip's targets number joint variables first, then the root's six
  // coordinates (clipTarget()); channels[i] says what clip.tracks()[i] drives.
  animation::Clip clip;
  std::vector<AnimatedChannel> channels;
  std::optional<animation::RotationTrack> rootRotation;  // all three angles keyed together

  std::vector<MeshSpec> meshes;
  // The folders under which the scene may read files, absolute: its own (a URDF's, for a .urdf),
  // LoadOptions::allowedPaths and packagePaths. What the mesh files' textures are confined to.
  std::vector<std::filesystem::path> readableFolders;
  // The cameras, at least one: a scene's 'camera' (named "default"; the automatic one when the
  // scene gives none) or its 'cameras', in the file's order.
  std::vector<CameraSpec> cameras{CameraSpec{}};
  // The camera named `name`, or -1.
  int findCamera(std::string_view cameraName) const;

  // The clip's target number for a channel target: a joint variable's index, or figure.dof() +
  // 0..2 for the root position's x, y, z, + 3..5 for its angles psi_x, theta_y, phi_z.
  int clipTarget(const ChannelTarget& target) const;

  // The file's unit of what a channel drives: its name ("deg", "mm") and how many file units make
  // one radian or metre. A joint's comes from its type's variable kind (jointTraits).
  struct FileUnit {
    std::string name;
    double perInternal = 1.0;
  };
  FileUnit unitOf(const ChannelTarget& target) const;

  int frameCount() const { return animation::frameCount(timing); }
  double frameTime(int frame) const { return animation::frameTime(timing, frame); }

  // The pose at time t: joint variables (radians, metres; unkeyed joints are 0, mimic joints
  // follow their source) and the root's placement in the world. q must hold figure.dof() values.
  void sample(double t, std::span<double> q, Eigen::Isometry3d& X_WR) const;
};

// Which of a URDF link's geometry is drawn: its <visual> elements, or its <collision> ones.
enum class UrdfGeometry { Visual, Collision };

struct LoadOptions {
  // Folders besides the scene's own from which mesh files may be read.
  std::vector<std::filesystem::path> allowedPaths{};
  // Folders searched (recursively) for the ROS packages that package://NAME/... mesh paths name:
  // a folder holding a package.xml is the package its <name> says. Files under them are allowed.
  std::vector<std::filesystem::path> packagePaths{};
  UrdfGeometry geometry = UrdfGeometry::Visual;
};

// Loads and validates a scene file: a YAML (or JSON) scene, or a URDF robot (`.urdf`; a `.xacro`
// is refused, it must be expanded first). Throws SceneError (all located errors of the file,
// formatted) for bad scene text, including a mesh path that does not exist or leaves the allowed
// folders.
Scene loadScene(const std::filesystem::path& file, const LoadOptions& options = {});

// The same from text in memory; fileName is used in messages and to resolve relative mesh paths.
Scene parseScene(std::string_view text, const std::filesystem::path& fileName,
                 const LoadOptions& options = {});

}  // namespace articula::scene
