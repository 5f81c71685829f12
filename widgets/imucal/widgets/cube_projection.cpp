#include "imucal/widgets/cube_projection.h"

#include <algorithm>
#include <cmath>

#include "imucal/model/units.h"

namespace imucal::widgets {

namespace {

constexpr double kCameraAzimuth = 145.0 * units::kDeg;   // from North towards East: south-east
constexpr double kCameraElevation = 28.0 * units::kDeg;  // above the horizon
/// Radius (body units) of everything drawn: cube corners, axis arrows, the turn arrow.
constexpr double kSceneRadius = 2.15;
constexpr double kInstructionShare = 0.14;  // of the height

}  // namespace

CubeProjection::CubeProjection(const QRectF& paintRect) {
  towardsCamera_ = Eigen::Vector3d(std::sin(kCameraAzimuth) * std::cos(kCameraElevation),
                                   std::cos(kCameraAzimuth) * std::cos(kCameraElevation),
                                   std::sin(kCameraElevation));
  // Looking along -towardsCamera with U up on the screen.
  const Eigen::Vector3d forward = -towardsCamera_;
  right_ = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  up_ = right_.cross(forward);

  const double bandHeight = kInstructionShare * paintRect.height();
  instructionRect_ = QRectF(paintRect.left(), paintRect.bottom() - bandHeight, paintRect.width(), bandHeight);
  const QRectF sceneRect(paintRect.left(), paintRect.top(), paintRect.width(), paintRect.height() - bandHeight);
  centre_ = sceneRect.center();
  scale_ = std::min(sceneRect.width(), sceneRect.height()) / (2.0 * kSceneRadius);
}

QPointF CubeProjection::toScreen(const Eigen::Vector3d& p_n) const {
  return {centre_.x() + scale_ * p_n.dot(right_), centre_.y() - scale_ * p_n.dot(up_)};
}

}  // namespace imucal::widgets
