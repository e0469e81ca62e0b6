#pragma once
/// @file Min/max decimation of a series to the pixel width: per bucket of x the first, lowest,
/// highest and last points, in x order, so a million samples draw as a few thousand points
/// without losing a peak.

#include <QPointF>
#include <QVector>

#include <vector>

namespace sp::ui {

/// Points of (x[i], y[i]) with x in [x0, x1] (x sorted ascending), decimated into `buckets`
/// buckets. Non-finite y values are skipped; y values above `clip` are drawn at `clip`.
QVector<QPointF> decimateMinMax(const std::vector<double>& x, const std::vector<double>& y, double x0,
                                double x1, int buckets, double clip = 1e300);

} // namespace sp::ui
