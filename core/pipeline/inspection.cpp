#include "core/pipeline/inspection.h"

#include "core/planning/vlc.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sp::pipeline {

namespace {

using planning::PathPiece;

/// Samples per piece: enough for a smooth picture and plot, bounded for million-piece paths.
int samplesFor(const PathPiece& p)
{
    const double len = p.length();
    if (p.kind == PathPiece::Kind::Arc)
        return std::clamp(static_cast<int>(std::ceil(std::abs(p.sweep) / 0.1)), 4, 256);
    const bool straight = (p.bz.p1 - 0.5 * (p.bz.p0 + p.bz.p2)).squaredNorm() < 1e-18 * (1.0 + len * len);
    // A line is sampled along its length too: its speed rises and falls along it.
    return straight ? std::clamp(static_cast<int>(std::ceil(len / 2.0)), 1, 32)
                    : std::clamp(static_cast<int>(std::ceil(len / 0.5)), 4, 32);
}

void addOriginalProgram(const gcode::Program& program, ToolpathSamples& out)
{
    using gcode::MotionType;
    Vec3 last = program.start;
    bool haveLast = false;
    for (std::size_t i = 0; i < program.motions.size(); ++i) {
        const gcode::Motion& m = program.motions[i];
        const Vec3 start = program.motionStart(i);
        const std::uint32_t line = program.motionLine(i);
        const std::uint8_t kind = m.type == MotionType::Rapid ? ToolpathSamples::Rapid : ToolpathSamples::Feed;
        if (!haveLast || (start - last).squaredNorm() > 1e-18) {
            out.points.push_back(start);
            out.kind.push_back(ToolpathSamples::StripStart);
            out.line.push_back(line);
        }
        auto add = [&](const Vec3& p) {
            out.points.push_back(p);
            out.kind.push_back(kind);
            out.line.push_back(line);
        };
        if (m.type == MotionType::ArcCW || m.type == MotionType::ArcCCW) {
            const gcode::ArcData& arc = program.arcs[static_cast<std::size_t>(m.arc)];
            const gcode::ArcGeometry g = gcode::arcGeometry(arc, start, m.end, m.type == MotionType::ArcCW);
            const int n = std::clamp(static_cast<int>(std::ceil(std::abs(g.sweep) / 0.1)), 2, 4096);
            for (int k = 1; k < n; ++k)
                add(gcode::arcPoint(arc, g, start, m.end, static_cast<double>(k) / n));
        } else if (m.type == MotionType::Quadratic || m.type == MotionType::Nurbs) {
            const geometry::QuadraticBSpline& bs = program.splines[static_cast<std::size_t>(m.arc)];
            if (bs.valid()) {
                const int n = 8 * static_cast<int>(std::max<std::size_t>(1, bs.spanCount()));
                for (int k = 1; k < n; ++k)
                    add(bs.point(bs.startParameter() +
                                 (bs.endParameter() - bs.startParameter()) * k / n));
            }
        }
        add(m.end);
        last = m.end;
        haveLast = true;
    }
}

} // namespace

namespace {

/// The plan's profile along its pieces, walked forward: the speed and time at (piece, u) for
/// non-decreasing (piece, u).
class ProfileWalker {
public:
    explicit ProfileWalker(const planning::Plan& plan) : m_plan(plan) {}

    /// Where piece pi is sampled: evenly (samplesFor), and where the profile changes from one
    /// closed-form curve to the next (the switching points of §4.1), so that a plot drawn
    /// through the samples follows the planned speed: an acceleration from a stop ends within
    /// micrometres at a low feed, far closer than the even samples.
    void parameters(std::size_t pi, bool continues, std::vector<double>& u) const
    {
        const int n = samplesFor(m_plan.pieces[pi]);
        u.clear();
        for (int k = continues ? 1 : 0; k <= n; ++k)
            u.push_back(static_cast<double>(k) / n);
        for (std::size_t a = m_arc; a < m_plan.arcs.size() && m_plan.arcs[a].piece <= pi; ++a)
            if (m_plan.arcs[a].piece == pi && m_plan.arcs[a].u0 > 0.0 && m_plan.arcs[a].u0 < 1.0)
                u.push_back(m_plan.arcs[a].u0);
        std::sort(u.begin(), u.end());
        u.erase(std::unique(u.begin(), u.end(), [](double a, double b) { return b - a < 1e-12; }), u.end());
    }

    /// The planned speed [mm/s] (|P'(u)| = speedScale) and time [s] at u on piece pi; where no
    /// arc covers it, the speed is 0 and `t` is left as it is.
    void at(std::size_t pi, double u, double speedScale, double& v, double& t)
    {
        while (m_arc + 1 < m_plan.arcs.size() &&
               (m_plan.arcs[m_arc].piece < pi || (m_plan.arcs[m_arc].piece == pi && m_plan.arcs[m_arc].u1 < u)))
            ++m_arc;
        v = 0.0;
        if (m_arc < m_plan.arcs.size() && m_plan.arcs[m_arc].piece == pi) {
            const planning::ProfileArc& arc = m_plan.arcs[m_arc];
            v = std::sqrt(std::max(0.0, planning::arcX(m_plan, arc, u))) * speedScale;
            t = arc.t0 + planning::arcTimeTo(m_plan, arc, std::max(u, arc.u0));
        }
    }

private:
    const planning::Plan& m_plan;
    std::size_t m_arc = 0;
};

/// The program's move nearest a point of the fitted path, searched near the last one found: the
/// samples go along the path, so the nearest move goes along the program.
class NearestMotion {
public:
    explicit NearestMotion(const gcode::Program& program) : m_program(program) {}
    /// A new segment covering motions [m0, m1] with about `samples` samples along it. A blend
    /// the controller makes into a line (PathSegment::blendIn) starts on the line before, so
    /// its moves from `before` on are searched too.
    void beginSegment(std::uint32_t before, std::uint32_t m0, std::uint32_t m1, std::size_t samples)
    {
        m_m0 = std::min(before, m0);
        m_m1 = m1;
        m_cursor = m_m0;
        const std::size_t moves = static_cast<std::size_t>(m_m1 - m_m0) + 1;
        m_ahead = 16 + 4 * (moves + samples - 1) / std::max<std::size_t>(samples, 1);
    }
    /// Distance [mm] to the nearest G1 move of the segment, and that move's index.
    double nearest(const Vec3& q, std::uint32_t& motion)
    {
        // Both ways: where the program goes back over itself (a V-carve's retrace) the nearest
        // move may have been a later one.
        const std::size_t from = m_cursor > m_m0 + m_ahead ? m_cursor - m_ahead : m_m0;
        const std::size_t to = std::min<std::size_t>(m_m1, m_cursor + m_ahead);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t mi = from; mi <= to; ++mi) {
            const Vec3 a = m_program.motionStart(mi), d = m_program.motions[mi].end - a;
            const double len2 = d.squaredNorm();
            const double t = len2 > 0.0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
            const double dist = (a + t * d - q).norm();
            if (dist < best) {
                best = dist;
                m_cursor = mi;
            }
        }
        motion = static_cast<std::uint32_t>(m_cursor);
        return best;
    }

private:
    const gcode::Program& m_program;
    std::uint32_t m_m0 = 0, m_m1 = 0;
    std::size_t m_cursor = 0, m_ahead = 16;
};

// The fitted path and the velocity profile: the plan's pieces, sampled, with the profile arcs
// walked alongside (they are in time order, so in piece and parameter order).
class PlanSampler {
public:
    PlanSampler(const PipelineResult& r, Inspection& out)
        : m_r(r), m_plan(r.plan), m_out(out), m_nearest(r.program), m_profile(r.plan),
          m_motionEndS(r.program.motions.size(), -1.0)
    {
    }

    /// Per motion of the program, the fitted path's arc length where it ends (the farthest
    /// vertex nearest it; a motion with none: the one before), non-decreasing [mm].
    const std::vector<double>& motionEndS() const { return m_motionEndS; }

    /// False when cancelled.
    bool run(const util::CancelToken* cancel)
    {
        m_out.minSpeed = std::numeric_limits<float>::infinity();
        for (std::size_t pi = 0; pi < m_plan.pieces.size(); ++pi) {
            if (cancel != nullptr && (pi & 4095) == 0 && cancel->cancelled())
                return false;
            piece(pi);
        }
        markSlowest();
        double s = 0.0;
        for (double& e : m_motionEndS)
            s = e = std::max(e, s);
        return true;
    }

private:
    /// What the piece is: a span of a fitted spline (or one of its blends), a fitted arc or
    /// line, a blend the controller makes between two lines, or a move passed through.
    ElementKind kindOf(std::size_t pi, const fitting::PathSegment& seg) const
    {
        const PathPiece& p = m_plan.pieces[pi];
        if (p.rapid)
            return ElementKind::Rapid;
        if (seg.run < 0)
            return ElementKind::PassedThrough;
        switch (seg.type) {
        case fitting::SegmentType::BSpline: {
            const auto& blends = m_r.path.splineInfo[static_cast<std::size_t>(seg.spline)].blendSpans;
            return std::binary_search(blends.begin(), blends.end(), static_cast<std::uint32_t>(m_spanInSegment))
                       ? ElementKind::Blend
                       : ElementKind::Spline;
        }
        case fitting::SegmentType::Arc:
            return ElementKind::Arc;
        case fitting::SegmentType::Line:
            // buildPieces puts a controller blend before the line it leads into.
            return pi + 1 < m_plan.pieces.size() && m_plan.pieces[pi + 1].segment == p.segment ? ElementKind::Blend
                                                                                                 : ElementKind::Line;
        }
        return ElementKind::Spline;
    }

    /// Entering piece pi: its place in its segment, and for a new segment the motions it covers.
    void enterPiece(std::size_t pi, const fitting::PathSegment& seg)
    {
        const PathPiece& p = m_plan.pieces[pi];
        if (pi > 0 && m_plan.pieces[pi - 1].segment == p.segment) {
            ++m_spanInSegment;
            return;
        }
        m_spanInSegment = 0;
        std::size_t samples = 0;
        for (std::size_t k = pi; k < m_plan.pieces.size() && m_plan.pieces[k].segment == p.segment; ++k)
            samples += static_cast<std::size_t>(samplesFor(m_plan.pieces[k]));
        const bool blendIn = seg.blendIn && p.segment > 0;
        m_nearest.beginSegment(blendIn ? m_r.path.segments[p.segment - 1].firstMotion : seg.firstMotion,
                               seg.firstMotion, seg.lastMotion, samples);
        // A cutting run starts after a rapid or where the fitted G1 run changes.
        if (!p.rapid && (m_lastFeedRun == kNoRun || seg.run != m_lastFeedRun || seg.run < 0 || m_afterRapid))
            m_out.runStarts.push_back(m_out.fitted.points.size());
        if (p.rapid)
            m_afterRapid = true;
        else {
            m_afterRapid = false;
            m_lastFeedRun = seg.run;
        }
    }

    void piece(std::size_t pi)
    {
        const PathPiece& p = m_plan.pieces[pi];
        const auto& seg = m_r.path.segments[p.segment];
        enterPiece(pi, seg);
        const ElementKind element = kindOf(pi, seg);
        planning::SpeedBounds b = m_plan.bounds;
        b.feed = p.feedCap;
        auto& f = m_out.fitted;
        auto& prof = m_out.profile;
        const bool continues = pi > 0 && (p.point(0.0) - m_last).squaredNorm() < 1e-18;
        if (p.stopBefore && pi > 0)
            m_out.stops.push_back(continues ? f.points.size() - 1 : f.points.size());
        m_profile.parameters(pi, continues, m_u);
        for (const double u : m_u) {
            const bool first = u == 0.0;
            const Vec3 q = p.point(u);
            const bool start = f.points.empty() || first;
            if (!start)
                m_s += (q - m_last).norm();
            Vec3 d1, d2;
            p.derivatives(u, d1, d2);
            double v = 0.0;
            double t = f.t.empty() ? 0.0 : f.t.back();
            m_profile.at(pi, u, d1.norm(), v, t);
            const double vlcX = planning::accelerationLimitX(d1, d2, b.acceleration);
            const double vlc = std::isfinite(vlcX) ? std::sqrt(vlcX) * d1.norm()
                                                   : std::numeric_limits<double>::infinity();
            std::uint32_t line = seg.firstLine;
            float deviation = 0.0f;
            if (seg.run >= 0) { // fitted from G1 moves: how far from them, and from which line
                std::uint32_t motion = seg.firstMotion;
                deviation = static_cast<float>(m_nearest.nearest(q, motion));
                line = m_r.program.motionLine(motion);
                m_out.maxDeviation = std::max(m_out.maxDeviation, deviation);
                m_motionEndS[motion] = std::max(m_motionEndS[motion], m_s);
            } else if (seg.lastMotion < m_motionEndS.size()) {
                m_motionEndS[seg.lastMotion] = std::max(m_motionEndS[seg.lastMotion], m_s);
            }
            f.points.push_back(q);
            f.kind.push_back(start ? ToolpathSamples::StripStart
                                   : (p.rapid ? ToolpathSamples::Rapid : ToolpathSamples::Feed));
            f.line.push_back(line);
            f.speed.push_back(static_cast<float>(v));
            f.s.push_back(m_s);
            f.t.push_back(t);
            f.element.push_back(static_cast<std::uint8_t>(element));
            f.deviation.push_back(deviation);
            m_feedCap.push_back(static_cast<float>(p.feedCap));
            if (!p.rapid) {
                m_out.maxSpeed = std::max(m_out.maxSpeed, static_cast<float>(v));
                m_out.minSpeed = std::min(m_out.minSpeed, static_cast<float>(v));
            }
            prof.s.push_back(m_s);
            prof.vlc.push_back(vlc);
            prof.cap.push_back(planning::speedLimit(d1, d2, b));
            prof.v.push_back(v);
            m_last = q;
        }
    }

    /// The slowest place that is not a stop: the lowest local minimum of the planned speed
    /// above zero on the cutting moves (the approach to a stop falls to zero, no minimum there),
    /// below 98% of the feed in force (a program that runs at its feed has none).
    void markSlowest()
    {
        const auto& f = m_out.fitted;
        float best = std::numeric_limits<float>::infinity();
        for (std::size_t i = 1; i + 1 < f.points.size(); ++i) {
            if (f.kind[i] != ToolpathSamples::Feed || f.kind[i + 1] != ToolpathSamples::Feed)
                continue;
            const float v = f.speed[i];
            if (v > kStoppedSpeed && v < 0.98f * m_feedCap[i] && v <= f.speed[i - 1] && v <= f.speed[i + 1] && v < best) {
                best = v;
                m_out.slowest = i;
            }
        }
        if (!std::isfinite(m_out.minSpeed))
            m_out.minSpeed = 0.0f;
    }

    static constexpr std::int32_t kNoRun = std::numeric_limits<std::int32_t>::min();
    const PipelineResult& m_r;
    const planning::Plan& m_plan;
    Inspection& m_out;
    NearestMotion m_nearest;
    ProfileWalker m_profile;
    std::vector<double> m_motionEndS;
    std::size_t m_spanInSegment = 0;
    std::vector<double> m_u; ///< the sample parameters of the current piece
    std::vector<float> m_feedCap; ///< per sample, its piece's feed bound [mm/s]
    std::int32_t m_lastFeedRun = kNoRun;
    bool m_afterRapid = false;
    double m_s = 0.0;
    Vec3 m_last = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// The original program's blended plan (PipelineResult::original) against the fitted path's arc
/// length: each of its pieces is placed by the program moves it covers, at the fitted path's arc
/// length where those moves end (`motionEndS`), so both speeds can be read at one place. A
/// controller blend, which belongs to the line it leads into, is centred on the corner.
bool sampleOriginalPlan(const OriginalPlans& original, const std::vector<double>& motionEndS, VelocityProfile& out,
                        const util::CancelToken* cancel)
{
    if (!original.blendedPlan)
        return true;
    const planning::Plan& plan = *original.blendedPlan;
    ProfileWalker walker(plan);
    std::vector<double> us;
    auto endOf = [&](std::int64_t m) {
        return m < 0 || motionEndS.empty() ? 0.0 : motionEndS[static_cast<std::size_t>(std::min<std::int64_t>(m, static_cast<std::int64_t>(motionEndS.size()) - 1))];
    };
    double last = 0.0;
    std::size_t first = 0, count = 0; // the pieces of the current segment (they are contiguous)
    for (std::size_t pi = 0; pi < plan.pieces.size(); ++pi) {
        if (cancel != nullptr && (pi & 4095) == 0 && cancel->cancelled())
            return false;
        const PathPiece& p = plan.pieces[pi];
        if (pi >= first + count) {
            first = pi;
            count = 0;
            while (first + count < plan.pieces.size() && plan.pieces[first + count].segment == p.segment)
                ++count;
        }
        if (p.rapid)
            continue;
        const auto [m0, m1] = original.segmentMotions[p.segment];
        const double s0 = endOf(static_cast<std::int64_t>(m0) - 1), s1 = endOf(m1);
        // The pieces of one segment share its stretch; a line's controller blend comes first.
        const bool lineWithBlend = count == 2 && original.segmentIsLine[p.segment];
        const bool blend = lineWithBlend && pi == first;
        const double k = lineWithBlend ? 0.0 : static_cast<double>(pi - first);
        const double parts = lineWithBlend ? 1.0 : static_cast<double>(count);
        const double len = p.length();
        walker.parameters(pi, false, us);
        for (const double u : us) {
            Vec3 d1, d2;
            p.derivatives(u, d1, d2);
            double v = 0.0, t = 0.0;
            walker.at(pi, u, d1.norm(), v, t);
            double s = blend ? s0 + (u - 0.5) * len : s0 + (s1 - s0) * (k + u) / parts;
            s = std::max(s, last); // in order, for the plots' search
            last = s;
            out.s.push_back(s);
            out.v.push_back(v);
        }
    }
    return true;
}

// Setpoint rows of a long stream: `stride` setpoints become two rows, their minima and maxima.
class SetpointGroups {
public:
    explicit SetpointGroups(SetpointSeries& out) : m_out(out) {}
    void add(double t, double s, const Vec3& position, const double (&row)[4])
    {
        if (m_n == 0) {
            m_t = t;
            m_s = s;
            m_position = position;
            for (int k = 0; k < 4; ++k)
                m_lo[k] = m_hi[k] = row[k];
        }
        for (int k = 0; k < 4; ++k) {
            m_lo[k] = std::min(m_lo[k], row[k]);
            m_hi[k] = std::max(m_hi[k], row[k]);
        }
        if (++m_n == m_out.stride)
            flush();
    }
    void flush()
    {
        if (m_n == 0)
            return;
        for (const double* row : {m_lo, m_hi})
            push(m_out, m_t, m_s, m_position, row);
        m_n = 0;
    }
    static void push(SetpointSeries& out, double t, double s, const Vec3& position, const double* row)
    {
        out.t.push_back(t);
        out.s.push_back(s);
        out.v.push_back(row[0]);
        out.ax.push_back(row[1]);
        out.ay.push_back(row[2]);
        out.az.push_back(row[3]);
        out.position.push_back(position);
    }

private:
    SetpointSeries& m_out;
    double m_t = 0.0, m_s = 0.0;
    Vec3 m_position = Vec3::Zero();
    double m_lo[4] = {}, m_hi[4] = {};
    std::size_t m_n = 0;
};

// Setpoints, realised speed and accelerations (grouped when the stream is long). False when
// cancelled.
bool sampleSetpoints(const planning::Plan& plan, const PipelineOptions& options, SetpointSeries& sp,
                     const util::CancelToken* cancel)
{
    sp.period = options.machine.period;
    sp.bounds = options.machine.acceleration;
    const std::size_t total = interpolation::setpointCount(plan, options.machine.period);
    sp.stride = total > kMaxSetpointRows ? (2 * total + kMaxSetpointRows - 1) / kMaxSetpointRows : 1;
    double travelled = 0.0;
    Vec3 prev = Vec3::Zero();
    bool first = true;
    bool stopped = false;
    SetpointGroups groups(sp);
    interpolation::interpolate(plan, options.machine.period, [&](const interpolation::Setpoint& p) {
        if (stopped)
            return;
        if (cancel != nullptr && (sp.count & 65535) == 0 && cancel->cancelled()) {
            stopped = true;
            return;
        }
        ++sp.count;
        const double chord = first ? 0.0 : (p.position - prev).norm();
        travelled += chord;
        const double row[4] = {first ? 0.0 : chord / options.machine.period, p.acceleration.x(),
                               p.acceleration.y(), p.acceleration.z()};
        prev = p.position;
        first = false;
        if (sp.stride == 1)
            SetpointGroups::push(sp, p.t, travelled, p.position, row);
        else
            groups.add(p.t, travelled, p.position, row);
    });
    groups.flush();
    return !stopped;
}

} // namespace

Inspection inspect(const PipelineResult& r, const PipelineOptions& options, const util::CancelToken* cancel)
{
    Inspection out;
    addOriginalProgram(r.program, out.original);
    if (cancel != nullptr && cancel->cancelled())
        return {};
    PlanSampler sampler(r, out);
    if (!sampler.run(cancel) || !sampleSetpoints(r.plan, options, out.setpoints, cancel))
        return {};
    out.motionEndS = sampler.motionEndS();
    if (r.original && !sampleOriginalPlan(*r.original, out.motionEndS, out.originalProfile, cancel))
        return {};
    return out;
}

VelocityProfile originalProfile(const OriginalPlans& original, const Inspection& inspection,
                                const util::CancelToken* cancel)
{
    VelocityProfile out;
    if (!sampleOriginalPlan(original, inspection.motionEndS, out, cancel))
        return {};
    return out;
}

namespace {

/// Index of the value of the sorted `values` nearest `x`.
std::size_t nearestIn(const std::vector<double>& values, double x)
{
    if (values.empty())
        return 0;
    const auto it = std::lower_bound(values.begin(), values.end(), x);
    if (it == values.end())
        return values.size() - 1;
    const std::size_t i = static_cast<std::size_t>(it - values.begin());
    if (i > 0 && x - values[i - 1] < *it - x)
        return i - 1;
    return i;
}

} // namespace

std::size_t nearestByArcLength(const ToolpathSamples& samples, double s) { return nearestIn(samples.s, s); }
std::size_t nearestByTime(const ToolpathSamples& samples, double t) { return nearestIn(samples.t, t); }

} // namespace sp::pipeline
