#pragma once
// Paints the cube view into any QPainter and rectangle: the widget, a QImage in a test,
// a page of the report. A shaded cube with labelled faces and the body axes at an
// attitude q_nb (attitude.h), seen by the fixed camera of cube_projection.h; optionally
// the next turn as a curved arrow about its body axis, and an instruction line. With
// live data: the attitude the unit should reach as a wireframe outline over the solid
// cube, with its body axes dashed where they differ from the cube's (a quarter turn
// leaves the cube's silhouette as it was: the axes show where the turn ends), and in the
// band below it a turn's progress ("45 of 90°") and its rate against
// the plan's, coloured by rateCue() (under the instruction when there is one).
//
// Painter's algorithm on a convex cube: faces turned away from the camera are culled,
// the visible ones never overlap. An arrow outside the cube beyond a visible face's
// plane cannot be hidden by the cube (a ray towards the camera only moves further out
// of that plane), one beyond a hidden face's plane can: the first are drawn after the
// faces, the second before.

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <QColor>
#include <QFont>
#include <QLineF>
#include <QPolygonF>
#include <QRectF>
#include <QString>

#include "imucal/model/attitude.h"
#include "imucal/sim/rotation_sequence.h"

class QPainter;

namespace imucal::widgets {

/// A turn about a body axis by `angle` (rad, > 0, right-handed about the signed axis).
struct TurnArrow {
  SignedAxis axis;
  double angle = 0.0;
};

/// How far a turn has gone, as measured, against the plan (SI: rad, rad/s).
struct TurnProgress {
  double turned = 0.0;    ///< the angle turned so far about the turn's axis
  double angle = 0.0;     ///< the planned angle
  double rate = 0.0;      ///< the rate about the axis now
  double planRate = 0.0;  ///< the plan's rate
};

/// The rate against the plan's: "about right" within a factor of kRateCueFactor of it
/// either way (a hand's rate varies by a good part of that within one turn, and the
/// planned 1 s ramps alone put the plateau a few % above the mean), "too slow" or "too
/// fast" beyond, "not turning" within kNotTurningShare of the plan's rate of 0 (before
/// the turn starts, after it ends), "wrong way" below that.
enum class RateCue { WrongWay, NotTurning, TooSlow, AboutRight, TooFast, Ramp };
inline constexpr double kRateCueFactor = 1.5;
inline constexpr double kNotTurningShare = 0.2;
RateCue rateCue(double rate, double planRate);
/// The cue of a turn under way: Ramp while it is within the planned ramps at its ends
/// (kTurnRampDuration: the rate rises from 0 and falls to 0 there, as planned; twice the
/// ramp's angle, for a hand's lag), else rateCue() of its rate.
RateCue turnCue(const TurnProgress& progress);
/// Purple, grey, amber, green, red; grey for a ramp.
QColor rateCueColour(RateCue cue);
/// "wrong way", "not turning", "too slow", "about right", "too fast", "starting or
/// stopping" (translated).
QString rateCueText(RateCue cue);
/// "45 of 90°" (whole degrees).
QString progressText(const TurnProgress& progress);
/// "3.1°/s — plan 3°/s · about right" (turnCue's).
QString rateText(const TurnProgress& progress);

/// Everything one picture of the cube shows.
struct CubeScene {
  Quaternion attitude = Quaternion::Identity();  ///< q_nb
  std::optional<TurnArrow> nextTurn;
  std::optional<Quaternion> outline;   ///< q_nb the unit should reach, drawn as edges only
  std::optional<TurnProgress> progress;
  QString instruction;
  bool faceLabels = true;
  bool bodyAxes = true;
};

void paintCube(QPainter& painter, const QRectF& rect, const CubeScene& scene);

/// Where paintCube() puts what could hide something else, in `rect`'s pixels (a test
/// checks that nothing does): the letter of each body axis, each axis arrow's shaft, the
/// box of each visible face's name, and the turn's angle (empty without a turn), with
/// `font` the painter's.
struct CubeLayout {
  std::array<QRectF, 3> axisLetters;
  std::array<QLineF, 3> axisShafts;
  std::vector<std::pair<SignedAxis, QPolygonF>> faceLabels;
  QRectF turnAngle;
};
CubeLayout cubeLayout(const QRectF& rect, const CubeScene& scene, const QFont& font);
/// The distance between a segment and a polygon's outline (0 where they cross, or the
/// segment starts inside): how far a face's label keeps from an axis arrow's shaft.
double segmentToPolygon(const QLineF& segment, const QPolygonF& polygon);

/// The colour of a face before shading: x red, y green, z blue; + faces dark, - faces
/// pale, so that sign and axis read apart in grey too.
QColor faceBaseColour(const SignedAxis& face);
/// The flat-shaded colour the face `face` (a body axis: its outward normal) is filled
/// with at attitude q_nb.
QColor faceFill(const SignedAxis& face, const Quaternion& q_nb);

}  // namespace imucal::widgets
