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
constexpr double kLabelShift = 0.55;     // face label off an axis arrow's root, at least
constexpr double kLabelRoom = 0.97;      // a face label's box stays within this of the face's centre
constexpr double kAxisArrowWidth = 0.045;         // an axis arrow's line, of the half edge
constexpr double kArrowHalo = 1.1 * kAxisArrowWidth;  // half its white halo (2.2 widths)
constexpr double kAngleLabelOffset = 0.6;  // the turn's angle, clear of its arc
/// A target axis is drawn where it differs from the cube's by more than this (rad).
constexpr double kTargetAxisAngle = 10.0 * units::kDeg;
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

/// Where a face's name goes: its in-face directions as the text runs (e1 right, e2 up,
/// upright as far as a quarter turn on the face allows) and its centre, moved away from
/// the body axis arrow that leaves the face's centre, if one does (body frame).
struct FaceLabelFrame {
  Eigen::Vector3d e1, e2, centre_b;
};

/// The shaft of body axis `axis`'s arrow, from the face it leaves to its tip.
QLineF axisShaft(const CubeProjection& projection, const Eigen::Matrix3d& C_nb, int axis) {
  return {projection.toScreen(C_nb.col(axis)), projection.toScreen(kAxisLength * C_nb.col(axis))};
}

QTransform faceLabelTransform(const CubeProjection& projection, const Eigen::Matrix3d& C_nb,
                              const FaceLabelFrame& frame);

/// `textBox`: the name's glyphs in face units about the label's centre (faceLabelBox).
FaceLabelFrame faceLabelFrame(const CubeProjection& projection, const Eigen::Matrix3d& C_nb, const SignedAxis& face,
                              bool arrowLeaves, const QRectF& textBox) {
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
  FaceLabelFrame frame{bestE1, bestE2, face.vector()};
  if (arrowLeaves) {
    // The in-face direction that looks opposite to the arrow on the screen.
    const auto screen = [&](const Eigen::Vector3d& v_b) {
      const Eigen::Vector3d v_n = C_nb * v_b;
      return Eigen::Vector2d(v_n.dot(projection.right()), -v_n.dot(projection.up()));
    };
    Eigen::Matrix2d toScreen;
    toScreen << screen(frame.e1), screen(frame.e2);
    const Eigen::Vector2d away = toScreen.fullPivLu().solve(-screen(face.vector()));
    if (away.allFinite() && away.norm() > 1e-9) {
      // As far as it takes to clear the arrow and its halo on the screen (a face seen
      // aslant foreshortens the shift), within the face.
      const Eigen::Vector2d w = away.normalized();
      const QLineF shaft = axisShaft(projection, C_nb, face.axis);
      const double clearance = 2.0 * kArrowHalo * projection.scale();  // the halo and as much again
      // The box's reach from the label's centre, in half edges.
      const double half1 = 0.01 * std::max(-textBox.left(), textBox.right());
      const double half2 = 0.01 * std::max(-textBox.top(), textBox.bottom());
      const Eigen::Vector3d centre = frame.centre_b;
      for (double shift = kLabelShift; std::abs(shift * w(0)) + half1 <= kLabelRoom &&
                                       std::abs(shift * w(1)) + half2 <= kLabelRoom;
           shift += 0.05) {
        frame.centre_b = centre + shift * (w(0) * frame.e1 + w(1) * frame.e2);
        if (segmentToPolygon(shaft, faceLabelTransform(projection, C_nb, frame).map(QPolygonF(textBox))) >= clearance)
          break;
      }
      if (frame.centre_b == centre) frame.centre_b = centre + kLabelShift * (w(0) * frame.e1 + w(1) * frame.e2);
    }
  }
  return frame;
}

/// An affine map from face units (1/100 of the half-edge, x along e1, y down along -e2,
/// 0 at the label's centre) onto the screen: exact, the projection being orthographic.
QTransform faceLabelTransform(const CubeProjection& projection, const Eigen::Matrix3d& C_nb,
                              const FaceLabelFrame& frame) {
  const auto screen = [&](const Eigen::Vector3d& v_b) {
    const Eigen::Vector3d v_n = C_nb * v_b;
    return Eigen::Vector2d(v_n.dot(projection.right()), -v_n.dot(projection.up()));  // pixels / scale, y down
  };
  const double k = projection.scale() / 100.0;
  const Eigen::Vector2d x = k * screen(frame.e1), y = -k * screen(frame.e2);
  const QPointF origin = projection.toScreen(C_nb * frame.centre_b);
  return {x(0), x(1), y(0), y(1), origin.x(), origin.y()};
}

QFont faceLabelFont(const QFont& base) {
  QFont font = base;
  font.setPixelSize(56);  // face units
  font.setBold(true);
  return font;
}

QString faceLabelText(const SignedAxis& face) { return QString::fromStdString(face.name()).toUpper(); }

/// Where a face's name is written, in face units about its centre, and the glyphs' box there.
constexpr QRectF kFaceLabelRect(-100.0, -100.0, 200.0, 200.0);
QRectF faceLabelBox(const QFont& font, const QString& text) {
  const QFontMetricsF metrics(font);
  const QRectF line = metrics.boundingRect(kFaceLabelRect, Qt::AlignCenter, text);
  return metrics.tightBoundingRect(text).translated(line.left(), line.top() + metrics.ascent());
}

/// The face's name printed on it (faceLabelFrame).
void paintFaceLabel(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb,
                    const SignedAxis& face, const QColor& fill, bool arrowLeaves) {
  const QFont font = faceLabelFont(painter.font());
  const FaceLabelFrame frame =
      faceLabelFrame(projection, C_nb, face, arrowLeaves, faceLabelBox(font, faceLabelText(face)));
  painter.save();
  painter.setTransform(faceLabelTransform(projection, C_nb, frame), true);
  painter.setFont(font);
  painter.setPen(luminance(fill) < 140.0 ? QColor(Qt::white) : QColor(30, 30, 30));
  painter.drawText(kFaceLabelRect, Qt::AlignCenter, faceLabelText(face));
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

/// The square the letter of body axis `axis` is centred in, beyond its arrow's tip.
QRectF axisLetterRect(const CubeProjection& projection, const Eigen::Matrix3d& C_nb, int axis) {
  const QPointF at = projection.toScreen((kAxisLength + 0.35) * C_nb.col(axis));
  const double half = 0.3 * projection.scale();
  return {at.x() - half, at.y() - half, 2.0 * half, 2.0 * half};
}

QFont axisLetterFont(const QFont& base, const CubeProjection& projection) {
  QFont font = base;
  font.setPixelSize(fontPixels(0.32 * projection.scale()));
  font.setBold(true);
  return font;
}

QFont turnAngleFont(const QFont& base, const CubeProjection& projection) {
  QFont font = base;
  font.setPixelSize(fontPixels(0.3 * projection.scale()));
  font.setBold(true);
  return font;
}

void paintBodyAxis(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb, int axis) {
  const Eigen::Vector3d direction_n = C_nb.col(axis);
  const QPointF from = projection.toScreen(direction_n);
  const QPointF to = projection.toScreen(kAxisLength * direction_n);
  QPainterPath shaft(from);
  shaft.lineTo(to);
  paintArrowPath(painter, shaft, to, to - from, kAxisArrowWidth * projection.scale(), axisColour(axis));

  painter.setFont(axisLetterFont(painter.font(), projection));
  painter.setPen(axisColour(axis));
  painter.drawText(axisLetterRect(projection, C_nb, axis), Qt::AlignCenter, QString(QChar(u'x' + axis)));
}

/// The plane of a turn's arrow: its centre beyond the cube on the camera's side, and
/// (u, v, axis) right-handed, u as far towards the camera as the plane goes.
struct TurnPlane {
  Eigen::Vector3d centre_n, u, v;
};

TurnPlane turnPlane(const CubeProjection& projection, const Eigen::Matrix3d& C_nb, const TurnArrow& turn) {
  const Eigen::Vector3d axis_n = C_nb * turn.axis.vector();
  const Eigen::Vector3d& d = projection.towardsCamera();
  TurnPlane plane;
  plane.centre_n = (axis_n.dot(d) >= 0.0 ? kTurnOffset : -kTurnOffset) * axis_n;
  Eigen::Vector3d u = d - d.dot(axis_n) * axis_n;
  if (u.norm() < 1e-6) u = axis_n.unitOrthogonal();
  plane.u = u.normalized();
  plane.v = axis_n.cross(plane.u);
  return plane;
}

/// The angle's text and where it goes: outside the arc (the gap lies on the screen's line
/// of the turn's own axis, whose letter it would cover), at the first of a few places
/// round it, a quarter turn from the gap first, that is within `bounds` and clear of every
/// axis letter (`letters`); failing all, the first kept inside the bounds.
QRectF turnAngleRect(const CubeProjection& projection, const Eigen::Matrix3d& C_nb, const TurnArrow& turn,
                     const QRectF& bounds, const QFont& font, const QString& text,
                     const std::array<QRectF, 3>& letters) {
  const TurnPlane plane = turnPlane(projection, C_nb, turn);
  const QFontMetricsF metrics(font);
  const QSizeF size(metrics.horizontalAdvance(text), metrics.height());
  const auto labelRect = [&](double phi) {
    const Eigen::Vector3d radial = std::cos(phi) * plane.u + std::sin(phi) * plane.v;
    const QPointF centre = projection.toScreen(plane.centre_n + (kTurnRadius + kAngleLabelOffset) * radial);
    return QRectF(centre - QPointF(0.5 * size.width(), 0.5 * size.height()), size);
  };
  const auto clear = [&](const QRectF& r) {
    return bounds.contains(r) && std::none_of(letters.begin(), letters.end(), [&](const QRectF& l) {
             return r.intersects(l.adjusted(0.25 * l.width(), 0.25 * l.height(), -0.25 * l.width(), -0.25 * l.height()));
           });
  };
  const double pi = units::kPi;
  for (const double phi : {1.5 * pi, 0.5 * pi, 1.75 * pi, 0.25 * pi, 0.0, 0.75 * pi, 1.25 * pi}) {
    const QRectF r = labelRect(phi);
    if (clear(r)) return r;
  }
  QRectF label = labelRect(1.5 * pi);
  label.moveLeft(std::clamp(label.left(), bounds.left(), std::max(bounds.left(), bounds.right() - size.width())));
  label.moveTop(std::clamp(label.top(), bounds.top(), std::max(bounds.top(), bounds.bottom() - size.height())));
  return label;
}

/// The letters of the three body axes.
std::array<QRectF, 3> axisLetterRects(const CubeProjection& projection, const Eigen::Matrix3d& C_nb) {
  return {axisLetterRect(projection, C_nb, 0), axisLetterRect(projection, C_nb, 1), axisLetterRect(projection, C_nb, 2)};
}

QString turnAngleText(const TurnArrow& turn) { return QStringLiteral("%1\u00B0").arg(std::lround(turn.angle / units::kDeg)); }

/// A 3/4 circle about the turn's axis in its plane (turnPlane), running in the positive
/// (right-handed) sense about the signed axis, head at the end; its angle beside it.
void paintTurnArrow(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb,
                    const TurnArrow& turn, const QRectF& bounds) {
  const TurnPlane plane = turnPlane(projection, C_nb, turn);
  const auto at = [&](double phi) {
    return projection.toScreen(plane.centre_n + kTurnRadius * (std::cos(phi) * plane.u + std::sin(phi) * plane.v));
  };
  const double start = units::kPi + 0.5 * (2.0 * units::kPi - kTurnSweep);
  QPainterPath arc(at(start));
  for (int i = 1; i <= kArcSegments; ++i) arc.lineTo(at(start + kTurnSweep * i / kArcSegments));
  const QPointF tip = at(start + kTurnSweep);
  const QPointF beforeTip = at(start + kTurnSweep * (kArcSegments - 1) / kArcSegments);
  const QColor colour(235, 120, 0);
  paintArrowPath(painter, arc, tip, tip - beforeTip, 0.07 * projection.scale(), colour);

  const QFont font = turnAngleFont(painter.font(), projection);
  painter.setFont(font);
  painter.setPen(colour.darker(130));
  const QString text = turnAngleText(turn);
  painter.drawText(turnAngleRect(projection, C_nb, turn, bounds, font, text, axisLetterRects(projection, C_nb)),
                   Qt::AlignCenter, text);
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

/// The body axes of the target attitude C_nb that point elsewhere than the cube's
/// (C_cube), dashed and paler, each with its letter: where the turn under way ends (the
/// outline of a cube after a quarter turn is the cube's own).
void paintTargetAxes(QPainter& painter, const CubeProjection& projection, const Eigen::Matrix3d& C_nb,
                     const Eigen::Matrix3d& C_cube) {
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d direction_n = C_nb.col(axis);
    if (std::acos(std::clamp(direction_n.dot(C_cube.col(axis)), -1.0, 1.0)) < kTargetAxisAngle) continue;
    QColor colour = axisColour(axis);
    colour.setAlpha(170);
    const QPointF from = projection.toScreen(direction_n), to = projection.toScreen(kAxisLength * direction_n);
    QPen pen(colour, std::max(1.0, 0.035 * projection.scale()), Qt::DashLine, Qt::FlatCap);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    painter.drawLine(from, to);
    QFont font = painter.font();
    font.setPixelSize(fontPixels(0.28 * projection.scale()));
    font.setBold(false);
    font.setItalic(true);
    painter.setFont(font);
    const QPointF at = projection.toScreen((kAxisLength + 0.3) * direction_n);
    const double half = 0.3 * projection.scale();
    painter.drawText(QRectF(at.x() - half, at.y() - half, 2.0 * half, 2.0 * half), Qt::AlignCenter,
                     QString(QChar(u'x' + axis)));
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
  painter.setPen(rateCueColour(turnCue(progress)));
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

double segmentToPolygon(const QLineF& segment, const QPolygonF& polygon) {
  if (polygon.containsPoint(segment.p1(), Qt::OddEvenFill)) return 0.0;
  const auto pointToSegment = [](const QPointF& p, const QLineF& s) {
    const QPointF d = s.p2() - s.p1();
    const double length2 = QPointF::dotProduct(d, d);
    const double t = length2 > 0.0 ? std::clamp(QPointF::dotProduct(p - s.p1(), d) / length2, 0.0, 1.0) : 0.0;
    return QLineF(p, s.p1() + t * d).length();
  };
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < polygon.size(); ++i) {
    const QLineF edge(polygon[i], polygon[(i + 1) % polygon.size()]);
    if (segment.intersects(edge, nullptr) == QLineF::BoundedIntersection) return 0.0;
    nearest = std::min({nearest, pointToSegment(segment.p1(), edge), pointToSegment(segment.p2(), edge),
                        pointToSegment(edge.p1(), segment), pointToSegment(edge.p2(), segment)});
  }
  return nearest;
}

RateCue turnCue(const TurnProgress& progress) {
  // The planned profile: raised-cosine ramps of kTurnRampDuration (a quarter of the turn
  // at most) at each end, a plateau between; a ramp turns half its time at the plateau rate.
  if (progress.planRate > 0.0 && progress.angle > 0.0) {
    const double duration = progress.angle / progress.planRate;
    const double ramp = std::min(kTurnRampDuration, 0.25 * duration);
    const double rampAngle = 0.5 * ramp * progress.angle / (duration - ramp);
    const double margin = 2.0 * rampAngle;
    if (progress.turned < margin || progress.turned > progress.angle - margin) return RateCue::Ramp;
  }
  return rateCue(progress.rate, progress.planRate);
}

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
    case RateCue::Ramp: return {110, 110, 110};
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
    case RateCue::Ramp: return QCoreApplication::translate("imucal::widgets::CubeView", "starting or stopping");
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
           rateCueText(turnCue(progress)));
}

CubeLayout cubeLayout(const QRectF& rect, const CubeScene& scene, const QFont& font) {
  const CubeProjection projection(rect);
  const Eigen::Matrix3d C_nb = scene.attitude.normalized().toRotationMatrix();
  CubeLayout layout;
  for (int axis = 0; axis < 3; ++axis) {
    layout.axisLetters[std::size_t(axis)] = axisLetterRect(projection, C_nb, axis);
    layout.axisShafts[std::size_t(axis)] = axisShaft(projection, C_nb, axis);
  }
  for (const SignedAxis& face : allFaces()) {
    if ((C_nb * face.vector()).dot(projection.towardsCamera()) <= 0.0) continue;
    // The glyphs' box as painted, in face units, then onto the screen.
    const QRectF box = faceLabelBox(faceLabelFont(font), faceLabelText(face));
    const FaceLabelFrame frame = faceLabelFrame(projection, C_nb, face, scene.bodyAxes && face.sign > 0, box);
    layout.faceLabels.emplace_back(face, faceLabelTransform(projection, C_nb, frame).map(QPolygonF(box)));
  }
  if (scene.nextTurn)
    layout.turnAngle = turnAngleRect(projection, C_nb, *scene.nextTurn, rect, turnAngleFont(font, projection),
                                     turnAngleText(*scene.nextTurn), layout.axisLetters);
  return layout;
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

  if (scene.outline) {
    const Eigen::Matrix3d target = scene.outline->normalized().toRotationMatrix();
    paintOutline(painter, projection, target);
    if (scene.bodyAxes) paintTargetAxes(painter, projection, target, C_nb);
  }
  if (scene.bodyAxes)
    for (int axis = 0; axis < 3; ++axis)
      if (facesCamera(C_nb.col(axis))) paintBodyAxis(painter, projection, C_nb, axis);
  if (scene.nextTurn) paintTurnArrow(painter, projection, C_nb, *scene.nextTurn, rect);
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
