// Scene's member functions: sampling a pose goes through the clip and the root's rotation track.
#include <algorithm>
#include <array>

#include "kinematics/state_vector.hpp"
#include "scene/scene.hpp"

namespace articula::scene {

int Scene::clipTarget(const ChannelTarget& target) const {
  switch (target.kind) {
    case ChannelTarget::Kind::Joint:
      return target.index;
    case ChannelTarget::Kind::RootPosition:
      return figure.dof() + target.index;
    case ChannelTarget::Kind::RootAngle:
      return figure.dof() + 3 + target.index;
  }
  return target.index;  // unreachable: every kind is listed above
}

void Scene::sample(double t, std::span<double> q, Eigen::Isometry3d& X_WR) const {
  std::fill(q.begin(), q.end(), 0.0);
  clip.sampleRange(t, 0, q.first(static_cast<std::size_t>(figure.dof())));
  kinematics::applyMimics(figure, q);
  // The root's position and angles, where no channel drives them as placed by 'figure.root'.
  std::array<double, 6> root{rootPosition[0], rootPosition[1], rootPosition[2],
                             rootRpy[0],      rootRpy[1],      rootRpy[2]};
  clip.sampleRange(t, figure.dof(), root);
  X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(root[0], root[1], root[2]);
  X_WR.linear() = rootRotation ? rootRotation->sample(t).toRotationMatrix()
                               : kinematics::rpyRotation(root[3], root[4], root[5]);
}

bool CameraSpec::keyed(CameraValue value) const {
  return std::any_of(keys.tracks().begin(), keys.tracks().end(),
                     [&](const animation::Clip::Track& track) { return track.target == static_cast<int>(value); });
}

int Scene::findCamera(std::string_view cameraName) const {
  for (std::size_t c = 0; c < cameras.size(); ++c)
    if (cameras[c].name == cameraName) return static_cast<int>(c);
  return -1;
}

Scene::FileUnit Scene::unitOf(const ChannelTarget& target) const {
  const FileUnit angle{angleUnit, 1.0 / angleScale}, length{lengthUnit, 1.0 / lengthScale};
  switch (target.kind) {
    case ChannelTarget::Kind::RootAngle: return angle;
    case ChannelTarget::Kind::RootPosition: return length;
    case ChannelTarget::Kind::Joint: break;
  }
  switch (kinematics::jointTraits(figure.joint(figure.linkOfJoint(target.index)).type).variable) {
    case kinematics::JointVariable::Angle: return angle;
    case kinematics::JointVariable::Length: return length;
    case kinematics::JointVariable::None: break;  // a fixed joint has no variable to drive
  }
  return {"", 1.0};
}

}  // namespace articula::scene
