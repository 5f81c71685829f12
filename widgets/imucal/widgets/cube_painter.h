#pragma once
// Paints the cube view into any QPainter and rectangle: the widget, a QImage in a test,
// a page of the report. A shaded cube with labelled faces and the body axes at an
// attitude q_nb (attitude.h), seen by the fixed camera of cube_projection.h; optionally
// the next turn as a curved arrow about its body axis, and an instruction line.
//
// Painter's algorithm on a convex cube: faces turned away from the camera are culled,
// the visible ones never overlap. An arrow outside the cube beyond a visible face's
// plane cannot be hidden by the cube (a ray towards the camera only moves further out
// of that plane), one beyond a hidden face's plane can: the first are drawn after the
// faces, the second before.

#include <optional>

#include <QColor>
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

/// Everything one picture of the cube shows.
struct CubeScene {
  Quaternion attitude = Quaternion::Identity();  ///< q_nb
  std::optional<TurnArrow> nextTurn;
  QString instruction;
  bool faceLabels = true;
  bool bodyAxes = true;
};

void paintCube(QPainter& painter, const QRectF& rect, const CubeScene& scene);

/// The colour of a face before shading: x red, y green, z blue; + faces dark, - faces
/// pale, so that sign and axis read apart in grey too.
QColor faceBaseColour(const SignedAxis& face);
/// The flat-shaded colour the face `face` (a body axis: its outward normal) is filled
/// with at attitude q_nb.
QColor faceFill(const SignedAxis& face, const Quaternion& q_nb);

}  // namespace imucal::widgets
