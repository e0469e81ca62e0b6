#pragma once
/// @file Corner blending: where two fitted elements meet at an angle, a short tangent curve
/// replaces the corner inside the tolerance, so that the tool slows down there instead of
/// stopping.
///
/// The paper (§3.1, §4) stops at every breaking point: at a tangent discontinuity the speed
/// must be zero under finite acceleration. A blend (like LinuxCNC's `G64 P`) trims the end of
/// the element before and the start of the element after and joins the two cut points with one
/// or two quadratic spans tangent to both, so the speed at the corner is bounded by the blend's
/// curvature instead. Unlike `G64 P`, the result is checked two-sided against the original
/// polyline, together with the fit around it.

#include "core/geometry/quadratic_bezier.h"

#include <optional>
#include <vector>

namespace sp::fitting {

using geometry::QuadraticBezier;
using geometry::Vec3;

/// Tangent directions that differ by no more than this are one direction: such a join is C1
/// and needs no blend [rad].
inline constexpr double kC1Angle = 1e-9;
/// A join that turns by more than this is a reversal (the tool goes back the way it came): it
/// is not blended, the tool stops [rad] (175°).
inline constexpr double kMaxBlendTurn = 3.0543261909900767;
/// At most this part of a span's parameter range is trimmed from either end by a blend, so
/// blends at both ends of a one-span element never meet.
inline constexpr double kMaxTrim = 0.45;

/// The angle between the end tangent of `a` and the start tangent of `b` [rad], computed from
/// the cross and dot products (exact near zero, where acos is not); π when a leg is degenerate.
double joinAngle(const QuadraticBezier& a, const QuadraticBezier& b);

/// The polyline and the neighbourhood of one join, as blendCorner() needs them.
struct CornerSite {
    const std::vector<Vec3>* points = nullptr; ///< the run's polyline
    std::size_t corner = 0;     ///< index of the join's polyline point (end of a, start of b)
    std::size_t first = 0;      ///< first polyline point of the element before
    std::size_t last = 0;       ///< last polyline point of the element after
    /// The element before: its last span `a` on its original parameter range, of which
    /// [aStart, 1] is still in the path (a blend at its other end may have trimmed the start),
    /// and up to a few spans before it (all in the path as they are).
    QuadraticBezier a{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    double aStart = 0.0;
    std::vector<QuadraticBezier> aOthers;
    /// The element after: its first span `b` (original parameter range), and up to a few spans
    /// after it that no later blend trims. When b is the element's only span, the next blend
    /// may still trim [bKeep, 1] of it (bKeep = 1 − kMaxTrim), so only [bStart, bKeep] counts
    /// as covering the polyline here.
    QuadraticBezier b{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    double bKeep = 1.0;
    std::vector<QuadraticBezier> bOthers;
};

struct CornerBlend {
    double aEnd = 1.0;   ///< a is kept over [aStart, aEnd]
    double bStart = 0.0; ///< b is kept over [bStart, 1]
    std::vector<QuadraticBezier> spans; ///< one or two spans from a(aEnd) to b(bStart)
    double deviation = 0.0; ///< measured two-sided distance of the blend region [mm]
};

/// A blend for the join at site.corner within `tolerance`, or none when the join is already
/// C1 (turn ≤ kC1Angle), a reversal, or no blend passes the check (then the tool must stop).
///
/// Size: between two lines turning by θ, a blend that cuts ℓ from each deviates from the
/// corner by ℓ·sin(θ/2)/2, so ℓ starts at 1.8·tolerance/sin(θ/2) (90% of the tolerance),
/// limited to kMaxTrim of each span, and halves until the check passes.
/// Check (certified as the fit is): each blend span within `tolerance` of the polyline
/// segments near the corner (convex-hull subdivision), and every polyline point of the two
/// elements that the trimmed parts could have covered within `tolerance` of what remains.
std::optional<CornerBlend> blendCorner(const CornerSite& site, double tolerance);

} // namespace sp::fitting
