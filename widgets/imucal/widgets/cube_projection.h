#pragma once
// The fixed camera of the cube view: an orthographic 3/4 view of the navigation frame
// (ENU, z up) from the south-east and above, fitted into a paint rectangle. The cube
// has half-edge 1 in body units and sits at the origin; the bottom band of the
// rectangle is kept free for the instruction line.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QPointF>
#include <QRectF>

namespace imucal::widgets {

class CubeProjection {
 public:
  /// The projection that paintCube() uses for `paintRect`.
  explicit CubeProjection(const QRectF& paintRect);

  /// Screen position (pixels) of a point given in the navigation frame (ENU).
  QPointF toScreen(const Eigen::Vector3d& p_n) const;
  /// Distance along the line of sight towards the camera: larger is nearer.
  double depth(const Eigen::Vector3d& p_n) const { return p_n.dot(towardsCamera_); }
  /// Unit vector from the scene towards the camera (ENU).
  const Eigen::Vector3d& towardsCamera() const { return towardsCamera_; }
  /// The directions of n that point right and up on the screen (unit vectors, ENU).
  const Eigen::Vector3d& right() const { return right_; }
  const Eigen::Vector3d& up() const { return up_; }
  /// Pixels per body unit (the half-edge of the cube).
  double scale() const { return scale_; }
  /// The band below the scene where the instruction is written.
  const QRectF& instructionRect() const { return instructionRect_; }

 private:
  Eigen::Vector3d towardsCamera_, right_, up_;
  QPointF centre_;
  double scale_ = 1.0;
  QRectF instructionRect_;
};

}  // namespace imucal::widgets
