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
    return straight ? 1 : std::clamp(static_cast<int>(std::ceil(len / 0.5)), 4, 32);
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

// The fitted path and the velocity profile: the plan's pieces, sampled, with the profile arcs
// walked alongside (they are in time order, so in piece and parameter order). False when
// cancelled.
bool samplePlan(const PipelineResult& r, Inspection& out, const util::CancelToken* cancel)
{
    const planning::Plan& plan = r.plan;
    auto& f = out.fitted;
    auto& prof = out.profile;
    std::size_t arcIndex = 0;
    double s = 0.0;
    Vec3 last = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    for (std::size_t pi = 0; pi < plan.pieces.size(); ++pi) {
        if (cancel != nullptr && (pi & 4095) == 0 && cancel->cancelled())
            return false;
        const PathPiece& p = plan.pieces[pi];
        const auto& seg = r.path.segments[p.segment];
        planning::SpeedBounds b = plan.bounds;
        b.feed = p.feedCap;
        const int n = samplesFor(p);
        for (int k = (pi > 0 && (p.point(0.0) - last).squaredNorm() < 1e-18) ? 1 : 0; k <= n; ++k) {
            const double u = static_cast<double>(k) / n;
            const Vec3 q = p.point(u);
            const bool start = f.points.empty() || (k == 0);
            if (!start)
                s += (q - last).norm();
            Vec3 d1, d2;
            p.derivatives(u, d1, d2);
            while (arcIndex + 1 < plan.arcs.size() &&
                   (plan.arcs[arcIndex].piece < pi || (plan.arcs[arcIndex].piece == pi && plan.arcs[arcIndex].u1 < u)))
                ++arcIndex;
            double v = 0.0;
            if (arcIndex < plan.arcs.size() && plan.arcs[arcIndex].piece == pi)
                v = std::sqrt(std::max(0.0, planning::arcX(plan, plan.arcs[arcIndex], u))) * d1.norm();
            const double vlcX = planning::accelerationLimitX(d1, d2, b.acceleration);
            const double vlc = std::isfinite(vlcX) ? std::sqrt(vlcX) * d1.norm()
                                                   : std::numeric_limits<double>::infinity();
            f.points.push_back(q);
            f.kind.push_back(start ? ToolpathSamples::StripStart
                                   : (p.rapid ? ToolpathSamples::Rapid : ToolpathSamples::Feed));
            f.line.push_back(seg.firstLine);
            f.speed.push_back(static_cast<float>(v));
            f.s.push_back(s);
            out.maxSpeed = std::max(out.maxSpeed, static_cast<float>(v));
            prof.s.push_back(s);
            prof.vlc.push_back(vlc);
            prof.cap.push_back(planning::speedLimit(d1, d2, b));
            prof.v.push_back(v);
            last = q;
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
    if (!samplePlan(r, out, cancel) || !sampleSetpoints(r.plan, options, out.setpoints, cancel))
        return {};
    return out;
}

std::size_t nearestByArcLength(const ToolpathSamples& samples, double s)
{
    if (samples.s.empty())
        return 0;
    const auto it = std::lower_bound(samples.s.begin(), samples.s.end(), s);
    if (it == samples.s.end())
        return samples.s.size() - 1;
    const std::size_t i = static_cast<std::size_t>(it - samples.s.begin());
    if (i > 0 && s - samples.s[i - 1] < *it - s)
        return i - 1;
    return i;
}

} // namespace sp::pipeline
