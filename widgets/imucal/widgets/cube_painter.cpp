#include "imucal/widgets/cube_painter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/LU>
#include <QCoreApplication>
#include <QFont>
#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <QTransform>

#include "imucal/model/units.h"
#include "imucal/widgets/cube_projection.h"

namespace imucal::widgets {

namespace {

// Light from above and a little south-west, fixed in n: the top is brightest, the two
// sides the camera sees differ. Fill = base * (ambient + diffuse * max(0, n.L)).
const Eigen::Vector3d kLight_n = Eigen::Vector3d(-0.2, -0.6, 1.0).normalized();
constexpr double kAmbient = 0.62;
constexpr double kDiffuse = 0.38;

constexpr double kAxisLength = 1.85;     // body axis arrow tips, from the centre
constexpr double kTurnOffset = 1.3;      // turn arrow plane, along its axis
constexpr double kTurnRadius = 1.12;     // round the face's label, not through it
constexpr double kLabelShift = 0.42;     // face label off an axis arrow's root
constexpr double kTurnSweep = 1.5 * units::kPi;  // drawn arc; its gap faces away
constexpr int kArcSegments = 64;

/// The two in-face directions of a face, right-handed about its outward normal
/// (e1 x e2 = n): seen from outside, e1 points right and e2 up on the face.
void faceBasis(const SignedAxis& face, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  const Eigen::Vector3d a = Eigen::Vector3d::Unit((face.axis + 1) % 3);
  const Eigen::Vector3d b = Eigen::Vector3d::Unit((face.axis + 2) % 3);
  e1 = face.sign > 0 ? a : b;
  e2 = face.sign > 0 ? b : a;
}

std::array<SignedAxis, 6> allFaces() {
  return {{{0, 1}, {0, -1}, {1, 1}, {1, -1}, {2, 1}, {2, -1}}};
}

double luminance(const QColor& c) { return 0.299 * c.red() + 0.587 * c.green() + 0.114 * c.blue(); }

int fontPixels(double size) { return std::max(1, static_cast<int>(std::lround(size))); }

/// A line with a filled triangular head at `to`, drawn twice: a white halo, then the
/// colour, so that it reads over any face.
void paintArrowPath(QPainter& painter, const QPainterPath& shaft, const QPointF& tip, const QPointF& direction,
                    double width, const QColor& colour) {
  const double length = std::hypot(direction.x(), direction.y());
  QPolygonF head;
  if (length > 1e-9) {
    const QPointF u = direction / length;
    const QPointF normal(-u.y(), u.x());
    const double headLength = 4.5 * width, headHalfWidth = 2.2 * width;
    head << tip + u * headLength << tip + normal * headHalfWidth << tip - normal * headHalfWidth;
  }
  for (const bool halo : {true, false}) {
    const QColor c = halo ? QColor(255, 255, 255, 220) : colour;
    QPen pen(c, halo ? 2.2 * width : width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(shaft);
    if (!head.isEmpty()) {
      painter.setBrush(c);
      painter.drawPolygon(head);
    }
  }
}

QColor shaded(const SignedAxis& face, const Eigen::Vector3d& normal_n) {
  const double k = kAmbient + kDiffuse * std::max(0.0, normal_n.dot(kLight_n));
  const QColor base = faceBaseColour(face);
  const auto shade = [k](int channel) { return std::min(255, static_cast<int>(std::lround(k * channel))); };
  return {shade(base.red()), shade(base.green()), shade(base.blue())};
}

/// The face's name printed on it, upright as far as a quarter turn on the face allows,
/// and moved away from the body axis arrow that leaves its centre, if one does.
void paintFaceLabel(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb,
                    const SignedAxis& face, const QColor& fill, bool arrowLeaves) {
  Eigen::Vector3d e1, e2;
  faceBasis(face, e1, e2);
  // Quarter turns about the normal keep e1 x e2 = n (no mirror image): take the one
  // whose "up" points most nearly up on the screen.
  const auto upness = [&](const Eigen::Vector3d& v_b) { return (C_nb * v_b).dot(projection.up()); };
  Eigen::Vector3d bestE1 = e1, bestE2 = e2;
  for (int turn = 0; turn < 3; ++turn) {
    const Eigen::Vector3d turnedE1 = e2, turnedE2 = -e1;  // a quarter turn about n
    e1 = turnedE1;
    e2 = turnedE2;
    if (upness(e2) > upness(bestE2)) {
      bestE1 = e1;
      bestE2 = e2;
    }
  }
  e1 = bestE1;
  e2 = bestE2;
  const auto screen = [&](const Eigen::Vector3d& v_b) {
    const Eigen::Vector3d v_n = C_nb * v_b;
    return Eigen::Vector2d(v_n.dot(projection.right()), -v_n.dot(projection.up()));  // pixels / scale, y down
  };
  const Eigen::Vector3d normal_b = face.vector();
  Eigen::Vector3d centre_b = normal_b;
  if (arrowLeaves) {
    // The in-face direction that looks opposite to the arrow on the screen.
    Eigen::Matrix2d toScreen;
    toScreen << screen(e1), screen(e2);
    const Eigen::Vector2d away = toScreen.fullPivLu().solve(-screen(normal_b));
    if (away.allFinite() && away.norm() > 1e-9) {
      const Eigen::Vector2d w = away.normalized();
      centre_b += kLabelShift * (w(0) * e1 + w(1) * e2);
    }
  }

  // An affine map from face units (1/100 of the half-edge, x along e1, y down along
  // -e2) onto the screen: exact, the projection being orthographic.
  const double k = projection.scale() / 100.0;
  const Eigen::Vector2d x = k * screen(e1), y = -k * screen(e2);
  const QPointF origin = projection.toScreen(C_nb * centre_b);
  painter.save();
  painter.setTransform(QTransform(x(0), x(1), y(0), y(1), origin.x(), origin.y()), true);
  QFont font = painter.font();
  font.setPixelSize(56);
  font.setBold(true);
  painter.setFont(font);
  painter.setPen(luminance(fill) < 140.0 ? QColor(Qt::white) : QColor(30, 30, 30));
  painter.drawText(QRectF(-100.0, -100.0, 200.0, 200.0), Qt::AlignCenter,
                   QString::fromStdString(face.name()).toUpper());
  painter.restore();
}

void paintFace(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb,
               const SignedAxis& face, bool label, bool arrowLeaves) {
  Eigen::Vector3d e1, e2;
  faceBasis(face, e1, e2);
  const Eigen::Vector3d centre_b = face.vector();
  QPolygonF polygon;
  for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
    polygon << projection.toScreen(C_nb * (centre_b + a * e1 + b * e2));

  const QColor fill = shaded(face, C_nb * face.vector());
  painter.setPen(QPen(fill.darker(170), std::max(1.0, 0.02 * projection.scale()), Qt::SolidLine, Qt::SquareCap,
                      Qt::RoundJoin));
  painter.setBrush(fill);
  painter.drawPolygon(polygon);
  if (label) paintFaceLabel(painter, projection, C_nb, face, fill, arrowLeaves);
}

QColor axisColour(int axis) {
  static const std::array<QColor, 3> colours = {QColor(190, 20, 20), QColor(0, 130, 40), QColor(20, 50, 200)};
  return colours[axis];
}

void paintBodyAxis(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb, int axis) {
  const Eigen::Vector3d direction_n = C_nb.col(axis);
  const QPointF from = projection.toScreen(direction_n);
  const QPointF to = projection.toScreen(kAxisLength * direction_n);
  QPainterPath shaft(from);
  shaft.lineTo(to);
  paintArrowPath(painter, shaft, to, to - from, 0.045 * projection.scale(), axisColour(axis));

  QFont font = painter.font();
  font.setPixelSize(fontPixels(0.32 * projection.scale()));
  font.setBold(true);
  painter.setFont(font);
  painter.setPen(axisColour(axis));
  const QPointF at = projection.toScreen((kAxisLength + 0.35) * direction_n);
  const double half = 0.3 * projection.scale();
  painter.drawText(QRectF(at.x() - half, at.y() - half, 2.0 * half, 2.0 * half), Qt::AlignCenter,
                   QString(QChar(u'x' + axis)));
}

/// A 3/4 circle about the turn's axis in a plane beyond the cube on the camera's side,
/// running in the positive (right-handed) sense about the signed axis, head at the end.
void paintTurnArrow(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb,
                    const TurnArrow& turn) {
  const Eigen::Vector3d axis_n = C_nb * turn.axis.vector();
  const Eigen::Vector3d& d = projection.towardsCamera();
  const Eigen::Vector3d centre_n = (axis_n.dot(d) >= 0.0 ? kTurnOffset : -kTurnOffset) * axis_n;
  // u: in the plane, as far towards the camera as it goes; (u, v, axis) right-handed.
  Eigen::Vector3d u = d - d.dot(axis_n) * axis_n;
  if (u.norm() < 1e-6) u = axis_n.unitOrthogonal();
  u.normalize();
  const Eigen::Vector3d v = axis_n.cross(u);
  const auto at = [&](double phi) {
    return projection.toScreen(centre_n + kTurnRadius * (std::cos(phi) * u + std::sin(phi) * v));
  };

  const double start = units::kPi + 0.5 * (2.0 * units::kPi - kTurnSweep);
  QPainterPath arc(at(start));
  for (int i = 1; i <= kArcSegments; ++i) arc.lineTo(at(start + kTurnSweep * i / kArcSegments));
  const QPointF tip = at(start + kTurnSweep);
  const QPointF beforeTip = at(start + kTurnSweep * (kArcSegments - 1) / kArcSegments);
  const QColor colour(235, 120, 0);
  paintArrowPath(painter, arc, tip, tip - beforeTip, 0.07 * projection.scale(), colour);

  QFont font = painter.font();
  font.setPixelSize(fontPixels(0.3 * projection.scale()));
  font.setBold(true);
  painter.setFont(font);
  painter.setPen(colour.darker(130));
  const QPointF label = at(units::kPi);  // in the arc's gap
  const double half = 0.5 * projection.scale();
  painter.drawText(QRectF(label.x() - half, label.y() - half, 2.0 * half, 2.0 * half), Qt::AlignCenter,
                   QStringLiteral("%1\u00B0").arg(std::lround(turn.angle / units::kDeg)));
}

/// The twelve edges of the cube at C_nb, no fill: those of a face the camera sees solid
/// with a white halo, the ones behind dashed and pale.
void paintOutline(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb) {
  const auto facesCamera = [&](const Eigen::Vector3d& normal_b) {
    return (C_nb * normal_b).dot(projection.towardsCamera()) > 0.0;
  };
  const double width = 0.035 * projection.scale();
  painter.setBrush(Qt::NoBrush);
  for (const bool front : {false, true})
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d along = Eigen::Vector3d::Unit(axis);
      const Eigen::Vector3d a = Eigen::Vector3d::Unit((axis + 1) % 3), b = Eigen::Vector3d::Unit((axis + 2) % 3);
      for (const double sa : {-1.0, 1.0})
        for (const double sb : {-1.0, 1.0}) {
          // The edge along `axis` where the faces sa * a and sb * b meet.
          if ((facesCamera(sa * a) || facesCamera(sb * b)) != front) continue;
          const Eigen::Vector3d middle = sa * a + sb * b;
          const QLineF edge(projection.toScreen(C_nb * (middle - along)), projection.toScreen(C_nb * (middle + along)));
          if (front) {
            painter.setPen(QPen(QColor(255, 255, 255, 200), 2.6 * width, Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(edge);
            painter.setPen(QPen(QColor(20, 20, 20), width, Qt::SolidLine, Qt::RoundCap));
          } else {
            painter.setPen(QPen(QColor(20, 20, 20, 120), 0.6 * width, Qt::DashLine, Qt::FlatCap));
          }
          painter.drawLine(edge);
        }
    }
}

/// `font` at `pixels`, or smaller so that `text` fits `width`.
void fitFont(QFont& font, int pixels, const QString& text, double width) {
  font.setPixelSize(pixels);
  const double advance = QFontMetricsF(font).horizontalAdvance(text);
  if (advance > width) font.setPixelSize(fontPixels(pixels * width / advance));
}

/// A turn's progress and its rate cue, two lines centred in `rect`.
void paintProgress(QPainter& painter, const QRectF& rect, const TurnProgress& progress) {
  const QRectF first(rect.left(), rect.top(), rect.width(), 0.55 * rect.height());
  const QRectF second(rect.left(), first.bottom(), rect.width(), rect.height() - first.height());
  QFont font = painter.font();
  font.setBold(true);
  const QString done = progressText(progress), rate = rateText(progress);
  fitFont(font, fontPixels(0.8 * first.height()), done, rect.width());
  painter.setFont(font);
  painter.setPen(QColor(25, 25, 25));
  painter.drawText(first, Qt::AlignCenter, done);
  fitFont(font, fontPixels(0.75 * second.height()), rate, 0.96 * rect.width());
  painter.setFont(font);
  painter.setPen(rateCueColour(rateCue(progress.rate, progress.planRate)));
  painter.drawText(second, Qt::AlignCenter, rate);
}

void paintInstruction(QPainter& painter, const QRectF& band, const QString& text) {
  if (text.isEmpty()) return;
  QFont font = painter.font();
  font.setPixelSize(fontPixels(0.36 * band.height()));
  font.setBold(false);
  painter.setFont(font);
  painter.setPen(QColor(25, 25, 25));
  painter.drawText(band, Qt::AlignCenter | Qt::TextWordWrap, text);
}

}  // namespace

RateCue rateCue(double rate, double planRate) {
  if (rate < -kNotTurningShare * planRate) return RateCue::WrongWay;
  if (rate < kNotTurningShare * planRate) return RateCue::NotTurning;
  if (rate * kRateCueFactor < planRate) return RateCue::TooSlow;
  if (rate > kRateCueFactor * planRate) return RateCue::TooFast;
  return RateCue::AboutRight;
}

QColor rateCueColour(RateCue cue) {
  switch (cue) {
    case RateCue::WrongWay: return {150, 40, 170};
    case RateCue::NotTurning: return {110, 110, 110};
    case RateCue::TooSlow: return {200, 120, 0};
    case RateCue::AboutRight: return {0, 140, 50};
    case RateCue::TooFast: return {205, 30, 30};
  }
  return {};
}

QString rateCueText(RateCue cue) {
  switch (cue) {
    case RateCue::WrongWay: return QCoreApplication::translate("imucal::widgets::CubeView", "wrong way");
    case RateCue::NotTurning: return QCoreApplication::translate("imucal::widgets::CubeView", "not turning");
    case RateCue::TooSlow: return QCoreApplication::translate("imucal::widgets::CubeView", "too slow");
    case RateCue::AboutRight: return QCoreApplication::translate("imucal::widgets::CubeView", "about right");
    case RateCue::TooFast: return QCoreApplication::translate("imucal::widgets::CubeView", "too fast");
  }
  return {};
}

QString progressText(const TurnProgress& progress) {
  return QCoreApplication::translate("imucal::widgets::CubeView", "%1 of %2°")
      .arg(std::lround(progress.turned / units::kDeg))
      .arg(std::lround(progress.angle / units::kDeg));
}

QString rateText(const TurnProgress& progress) {
  const QLocale locale;
  return QCoreApplication::translate("imucal::widgets::CubeView", "%1°/s — plan %2°/s · %3")
      .arg(locale.toString(progress.rate / units::kDeg, 'f', 1),
           locale.toString(progress.planRate / units::kDeg, 'g', 3),
           rateCueText(rateCue(progress.rate, progress.planRate)));
}

QColor faceBaseColour(const SignedAxis& face) {
  static const std::array<QColor, 6> colours = {
      QColor(215, 48, 39),   QColor(250, 185, 175),  // +X, -X
      QColor(35, 150, 60),   QColor(195, 235, 160),  // +Y, -Y
      QColor(40, 90, 200),   QColor(175, 210, 250)}; // +Z, -Z
  return colours[2 * face.axis + (face.sign > 0 ? 0 : 1)];
}

QColor faceFill(const SignedAxis& face, const Quaternion& q_nb) {
  return shaded(face, q_nb.normalized() * face.vector());
}

void paintCube(QPainter& painter, const QRectF& rect, const CubeScene& scene) {
  const CubeProjection projection(rect);
  const Eigen::Matrix3d C_nb = scene.attitude.normalized().toRotationMatrix();
  const Eigen::Vector3d& d = projection.towardsCamera();
  const auto facesCamera = [&](const Eigen::Vector3d& direction_n) { return direction_n.dot(d) > 0.0; };

  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setRenderHint(QPainter::TextAntialiasing, true);

  if (scene.bodyAxes)
    for (int axis = 0; axis < 3; ++axis)
      if (!facesCamera(C_nb.col(axis))) paintBodyAxis(painter, projection, C_nb, axis);

  std::vector<SignedAxis> visible;
  for (const SignedAxis& face : allFaces())
    if (facesCamera(C_nb * face.vector())) visible.push_back(face);
  std::sort(visible.begin(), visible.end(), [&](const SignedAxis& a, const SignedAxis& b) {
    return projection.depth(C_nb * a.vector()) < projection.depth(C_nb * b.vector());
  });
  for (const SignedAxis& face : visible)
    paintFace(painter, projection, C_nb, face, scene.faceLabels, scene.bodyAxes && face.sign > 0);

  if (scene.outline) paintOutline(painter, projection, scene.outline->normalized().toRotationMatrix());
  if (scene.bodyAxes)
    for (int axis = 0; axis < 3; ++axis)
      if (facesCamera(C_nb.col(axis))) paintBodyAxis(painter, projection, C_nb, axis);
  if (scene.nextTurn) paintTurnArrow(painter, projection, C_nb, *scene.nextTurn);
  // The band below the cube: the instruction, the progress, or both one above the other.
  QRectF band = projection.instructionRect();
  if (scene.progress) {
    QRectF progressBand = band;
    if (!scene.instruction.isEmpty()) {
      band.setHeight(0.4 * band.height());
      progressBand.setTop(band.bottom());
    }
    paintProgress(painter, progressBand, *scene.progress);
  }
  paintInstruction(painter, band, scene.instruction);
  painter.restore();
}

}  // namespace imucal::widgets
