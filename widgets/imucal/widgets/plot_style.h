#pragma once
// Pens of the convergence plots: a colour-blind-safe palette (Okabe and Ito) and dash
// patterns, so that up to six series of a group, or six groups, read apart.

#include <QColor>
#include <QPen>

namespace imucal::widgets {

/// Colour k (0-5; wraps).
QColor seriesColour(int k);
/// A pen of colour `colour` with dash pattern `dash` (0 solid, then 1-5 distinct dashes).
QPen seriesPen(int colour, int dash, double width = 1.5);

/// The pens of the observability plot, which draws the weakest few terms in colour
/// and the rest faded: slot k (0-4) of the weakest, a pale grey for the rest, and a
/// plan's prediction as `achieved` dashed and thinner.
QPen emphasisedPen(int slot);
QPen fadedPen();
QPen predictedPen(const QPen& achieved);

}  // namespace imucal::widgets
