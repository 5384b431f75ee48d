// A urdfdom pose as an Eigen isometry (private to the simulator's URDF readers).
#pragma once

#include <Eigen/Geometry>

#include <urdf_model/pose.h>

namespace taugait::sim {

inline Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

}  // namespace taugait::sim
