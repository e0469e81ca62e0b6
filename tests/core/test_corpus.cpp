// Real programs written by others (../shared/testdata, see its README). Each must read without
// error and fit within 0.01 mm; the compression ratios are printed. Skips where the folder is
// absent.
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/export/fanuc_check.h"
#include "core/pipeline/pipeline.h"

#include "tests/core/fit_checker.h"
#include "tests/core/plan_checks.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

fs::path testdataDir()
{
    if (const char* env = std::getenv("SPLINEPOST_TESTDATA"))
        return env;
    return SPLINEPOST_TESTDATA_DIR;
}

std::vector<fs::path> corpusPrograms()
{
    std::vector<fs::path> out;
    const fs::path dir = testdataDir();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        return out;
    for (const auto& caseDir : fs::directory_iterator(dir)) {
        if (!caseDir.is_directory() || caseDir.path().filename().string().rfind("gcode_", 0) != 0)
            continue;
        for (const auto& f : fs::directory_iterator(caseDir.path())) {
            const std::string ext = f.path().extension().string();
            if (ext == ".ngc" || ext == ".nc" || ext == ".gcode")
                out.push_back(f.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// An export without its header comment and LinuxCNC's G64 line: the blocks that move.
std::string withoutHeaderAndPathControl(const std::string& text)
{
    std::string out;
    for (std::size_t at = 0; at < text.size();) {
        std::size_t eol = text.find('\n', at);
        eol = eol == std::string::npos ? text.size() : eol + 1;
        const std::string line = text.substr(at, eol - at);
        if (line.rfind("(SplinePost", 0) != 0 && line.rfind("G64 P", 0) != 0)
            out += line;
        at = eol;
    }
    return out;
}

// Every comment of a text, in order: (…) groups and ; to the end of the line.
std::vector<std::string> commentsIn(const std::string& text)
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '(') {
            const std::size_t close = text.find_first_of(")\n", i);
            out.push_back(text.substr(i, close - i + 1));
            i = close;
        } else if (text[i] == ';') {
            const std::size_t eol = text.find('\n', i);
            out.push_back(text.substr(i, eol - i));
            i = eol;
        }
        if (i == std::string::npos)
            break;
    }
    return out;
}

// The first comment of `original` that `exported` does not have in the same order, or empty.
std::string missingComment(const std::string& original, const std::string& exported)
{
    const std::vector<std::string> want = commentsIn(original), got = commentsIn(exported);
    std::size_t k = 0;
    for (const std::string& c : want) {
        while (k < got.size() && got[k].find(c) == std::string::npos)
            ++k;
        if (k == got.size())
            return c;
        ++k;
    }
    return {};
}

} // namespace

TEST(Corpus, EveryProgramReadsAndFitsWithinTolerance)
{
    const auto programs = corpusPrograms();
    if (programs.empty())
        GTEST_SKIP() << "no G-code corpus at " << testdataDir()
                     << " (set SPLINEPOST_TESTDATA to the shared testdata folder)";
    sp::pipeline::PipelineOptions o;
    o.tolerance = 0.01;
    o.checkSetpoints = true;
    sp::pipeline::PipelineOptions noArcs = o; // splines only
    noArcs.arcs = false;
    sp::pipeline::PipelineOptions paper = noArcs; // and stops at every corner, as the paper does
    paper.cornerBlend = false;
    std::printf("%-24s %8s %8s %8s %8s %6s %8s %9s %9s %9s %10s %7s %8s %8s %10s %7s %10s %7s\n", "program",
                "G01", "splines", "pieces", "lines", "arcs", "DP", "ratio", "piece", "vs DP", "cycle [s]",
                "stops", "blended", "acc", "unblended", "stops", "no arcs", "stops");
    for (const auto& path : programs) {
        SCOPED_TRACE(path.string());
        auto r = sp::pipeline::runPipeline(path.string(), o);
        ASSERT_TRUE(r.ok()) << r.error().message
                            << (r.error().diagnostics.empty() ? "" : "\n" + r.error().diagnostics[0].format());
        auto u = sp::pipeline::runPipeline(path.string(), paper);
        ASSERT_TRUE(u.ok());
        auto s = sp::pipeline::runPipeline(path.string(), noArcs);
        ASSERT_TRUE(s.ok());
        const auto& ps = r->programStats;
        const auto& fs = r->path.stats;
        EXPECT_LE(fs.maxDeviation, o.tolerance);
        EXPECT_LE(u->path.stats.maxDeviation, o.tolerance);
        // Without blends: never more elements than a polyline simplifier keeps at the same
        // tolerance (a blend adds a span at each corner it removes).
        const auto& us = u->path.stats;
        EXPECT_LE(us.pieces + us.lines, us.douglasPeuckerSegments);
        // Planned and interpolated within the bounds (issue: axis bound by at most 0.5%).
        for (const auto* res : {&*r, &*u}) {
            const auto& ip = *res->setpointCheck;
            EXPECT_GT(res->plan.time, 0.0);
            EXPECT_LE(ip.maxAxisAccRatio, 1.005);
            EXPECT_LE(ip.maxFeedRatio, 1.0 + 1e-6);
            EXPECT_NEAR(ip.duration, res->plan.time, o.machine.period);
        }
        // The planner stops inside a fitted run only at the joins the fit left as corners, and
        // those are true corners: reversals and plunges, hardly ever a blend that does not fit.
        EXPECT_EQ(sp::testing::stopsInsideRuns(*r), fs.c0Joins());
        EXPECT_LE(fs.c0NoBlend, (fs.c1Joins + fs.blendedCorners + fs.c0Joins()) / 100);
        // Blends never add a stop or time (splines only, with and without them) ...
        EXPECT_LE(s->plan.stops, u->plan.stops);
        EXPECT_LE(s->plan.feedTime, u->plan.feedTime * (1 + 1e-9));
        // ... and arcs, which are not blended, are kept only where their stops cost at most 5%
        // of a stretch's time (estimated; fitter.cpp): the whole program within that too.
        EXPECT_LE(r->plan.feedTime, s->plan.feedTime * 1.05);
        EXPECT_LE(fs.pieces + fs.lines + fs.arcs, s->path.stats.pieces + s->path.stats.lines);
        std::printf("%-24s %8zu %8zu %8zu %8zu %6zu %8zu %9.2f %9.2f %9.3f %10.2f %7zu %8zu %8.4f %10.2f %7zu %10.2f %7zu\n",
                    path.filename().string().c_str(), ps.g01Segments, fs.splines, fs.pieces, fs.lines,
                    fs.arcs, fs.douglasPeuckerSegments,
                    fs.splines ? double(ps.g01Segments) / double(fs.splines) : 0.0,
                    fs.pieces ? double(ps.g01Segments) / double(fs.pieces) : 0.0,
                    fs.douglasPeuckerSegments ? double(fs.pieces + fs.lines + fs.arcs) / double(fs.douglasPeuckerSegments) : 0.0,
                    r->plan.time, r->plan.stops, fs.blendedCorners, r->setpointCheck->maxAxisAccRatio,
                    u->plan.time, u->plan.stops, s->plan.time, s->plan.stops);
    }
}

#include "core/interpolation/interpolator.h"

// The setpoint stream is what a machine executes. On a fast machine (every feed raised to
// F10000, arcs and blends on) every program's plan is one continuous motion, and every second
// difference of the stream and every step between setpoints is within the bounds: the largest,
// not a percentile (a jump where two elements meet shows in a handful of setpoints only).
TEST(Corpus, SetpointStreamWithinTheBoundsAtHighFeed)
{
    const auto programs = corpusPrograms();
    if (programs.empty())
        GTEST_SKIP() << "no G-code corpus at " << testdataDir();
    sp::pipeline::PipelineOptions o;
    o.machine.acceleration = {2000, 2000, 1000};
    o.machine.maxFeed = 10000.0 / 60.0;
    o.machine.period = 0.001;
    o.machine.chordError = 0.0;
    o.ignoreProgramFeed = true;
    for (const auto& path : programs) {
        SCOPED_TRACE(path.string());
        auto r = sp::pipeline::runPipeline(path.string(), o);
        ASSERT_TRUE(r.ok());
        const auto c = sp::testing::planContinuity(r->plan);
        EXPECT_LE(c.maxGap, 1e-9) << "at arc " << c.worstArc << ", t = " << r->plan.arcs[c.worstArc].t0;
        EXPECT_LE(c.maxSpeedJump, 1e-4) << "at arc " << c.worstArc << ", t = " << r->plan.arcs[c.worstArc].t0;
        double worstAcc = 0.0, worstAt = 0.0;
        sp::geometry::Vec3 p1 = sp::geometry::Vec3::Zero(), p2 = p1;
        std::size_t n = 0;
        const auto stats = sp::interpolation::interpolate(r->plan, o.machine.period, [&](const auto& s) {
            // Second differences recomputed here from the positions, not taken from the stream.
            if (n >= 2)
                for (int i = 0; i < 3; ++i) {
                    const double a = std::abs(s.position[i] - 2.0 * p1[i] + p2[i]) /
                                     (o.machine.period * o.machine.period) / o.machine.acceleration[i];
                    if (a > worstAcc) {
                        worstAcc = a;
                        worstAt = s.t;
                    }
                }
            p2 = p1;
            p1 = s.position;
            ++n;
        });
        // The planner may follow the VLC where the axes exceed their bounds by rounding, at most
        // by a thousandth (kVlcFollowSlack in planner.cpp).
        EXPECT_LE(worstAcc, 1.0 + 1e-3) << "at t = " << worstAt;
        EXPECT_LE(stats.maxAxisAccRatio, 1.0 + 1e-3);
        // A stretch at the feed lasts what the plan's quadrature of its length says; the stream
        // steps along the length itself: they agree to about a millionth.
        EXPECT_LE(stats.maxStepRatio, 1.0 + 1e-6);
        EXPECT_LE(stats.maxFeedRatio, 1.0 + 1e-9);
        EXPECT_NEAR(stats.duration, r->plan.time, o.machine.period);
        std::printf("%-24s setpoints %8zu  max |a|/A %.6f (t = %.3f s)  max step/feed %.6f  gap %.1e  jump %.1e\n",
                    path.filename().string().c_str(), stats.points, worstAcc, worstAt, stats.maxStepRatio,
                    c.maxGap, c.maxSpeedJump);
    }
}

// The fitter's own bookkeeping, checked by the independent brute-force distance on the first
// runs of each program (the checker is quadratic, so only a bounded number of points).
TEST(Corpus, IndependentTwoSidedCheckOnRealRuns)
{
    const auto programs = corpusPrograms();
    if (programs.empty())
        GTEST_SKIP() << "no G-code corpus at " << testdataDir();
    sp::fitting::FitOptions fo;
    fo.tolerance = 0.01;
    for (const auto& path : programs) {
        SCOPED_TRACE(path.string());
        auto prog = sp::gcode::readProgramFile(path.string());
        ASSERT_TRUE(prog.ok());
        // Collect the first 1500 points of plain G1 motion, split where other motions intervene.
        std::vector<sp::geometry::Vec3> pts;
        std::size_t checked = 0;
        auto flush = [&]() {
            if (pts.size() >= 2) {
                sp::fitting::FittedPath fp;
                const auto elems = sp::fitting::fitPolyline(pts, sp::machine::MachineProfile{}, fo, fp);
                const double d = sp::testing::twoSidedDistance(pts, sp::testing::curveOf(pts, elems, fp), 16);
                EXPECT_LE(d, fo.tolerance * (1 + 1e-6));
                checked += pts.size();
            }
            pts.clear();
        };
        for (std::size_t i = 0; i < prog->motions.size() && checked < 1500; ++i) {
            const auto& m = prog->motions[i];
            const bool plain = m.type == sp::gcode::MotionType::Linear &&
                               !(prog->blocks[m.block].flags & sp::gcode::kExtraWords);
            if (!plain) {
                flush();
                continue;
            }
            if (pts.empty())
                pts.push_back(prog->motionStart(i));
            if ((m.end - pts.back()).norm() > 1e-9)
                pts.push_back(m.end);
            if (pts.size() >= 400)
                flush();
        }
        flush();
    }
}

#include "core/export/gcode_writer.h"
#include "core/pipeline/render_output.h"
#include "core/pipeline/verify.h"

// Every program exported as Fanuc and LinuxCNC code, as the CLI exports it, has no more blocks
// than Douglas–Peucker's polyline program at the same tolerance (so never more than its input)
// and, read back, is within the tolerance of the original, two-sided (what `--verify` checks).
// Machines: the default, and A = 2000, 2000, 1000 at F10000.
TEST(Corpus, ExportsReadBackWithinToleranceAndNoLongerThanDouglasPeucker)
{
    const auto programs = corpusPrograms();
    if (programs.empty())
        GTEST_SKIP() << "no G-code corpus at " << testdataDir();
    for (int machine = 0; machine < 2; ++machine)
        for (const auto& path : programs) {
            SCOPED_TRACE(path.string() + (machine ? " at F10000" : ""));
            std::string fanucMotion; // the fanuc export without its header, and its cycle time
            double fanucTime = 0.0;
            for (auto format : {sp::pipeline::OutputFormat::Fanuc, sp::pipeline::OutputFormat::LinuxCnc}) {
                sp::pipeline::PipelineOptions base;
                if (machine == 1) {
                    base.machine.acceleration = {2000, 2000, 1000};
                    base.machine.maxFeed = 10000.0 / 60.0;
                    base.ignoreProgramFeed = true;
                }
                const auto o = sp::pipeline::optionsForExport(base, format, -1);
                auto r = sp::pipeline::runPipeline(path.string(), o);
                ASSERT_TRUE(r.ok());
                const auto out = sp::pipeline::renderOutput(*r, o, format, -1);
                const auto& ps = r->programStats;
                const std::size_t dpBlocks = r->path.stats.douglasPeuckerSegments + (ps.motionBlocks - ps.g01Segments);
                EXPECT_LE(out.blocks, dpBlocks);
                EXPECT_LE(out.blocks, ps.motionBlocks);
                auto back = sp::gcode::readProgram(out.text, {});
                ASSERT_TRUE(back.ok()) << back.error().diagnostics.front().format();
                const auto v = sp::pipeline::comparePaths(r->program, *back, o.tolerance);
                EXPECT_TRUE(v.within(o.tolerance)) << v.maxDistance() << " " << v.axisProblem;
                EXPECT_EQ(missingComment(r->program.text, out.text), "") << "every comment kept, in order";
                // The same blocks plan the same, whatever the dialect's name (the corner model
                // of both is the blend within the corner tolerance).
                const std::string motion = withoutHeaderAndPathControl(out.text);
                if (format == sp::pipeline::OutputFormat::Fanuc) {
                    fanucMotion = motion;
                    fanucTime = r->plan.time;
                } else if (motion == fanucMotion) {
                    EXPECT_NEAR(r->plan.time, fanucTime, 1e-9 * fanucTime) << "the same blocks as fanuc";
                }
                std::printf("%-24s %-8s %s blocks %6zu -> %6zu (%.2f; DP %.2f, %.3fx DP), runs as polylines "
                            "%zu/%zu, feed time %.2f s, deviation %.5f mm\n",
                            path.filename().string().c_str(), sp::pipeline::outputFormatName(format),
                            machine ? "F10000" : "own F ", ps.motionBlocks, out.blocks,
                            double(ps.motionBlocks) / double(std::max<std::size_t>(1, out.blocks)),
                            double(ps.motionBlocks) / double(std::max<std::size_t>(1, dpBlocks)),
                            double(dpBlocks) / double(std::max<std::size_t>(1, out.blocks)),
                            r->representation->runsAsPolyline, r->representation->runs, r->plan.feedTime,
                            v.maxDistance());
            }
        }
}

// Every fanuc export of the corpus, in each smoothing mode and increment system, raises none of
// the alarms the Fanuc manuals list (the checker reads the text alone, apart from the writer),
// has no position, I J K or R word with more decimals than the increment, and reads back within
// the tolerance.
TEST(Corpus, FanucExportsRaiseNoAlarmInAnyModeOrIncrement)
{
    const auto programs = corpusPrograms();
    if (programs.empty())
        GTEST_SKIP() << "no G-code corpus at " << testdataDir();
    std::size_t curves = 0, startsChecked = 0;
    for (const auto& path : programs)
        for (const char* increment : {"IS-B", "IS-C"}) {
            SCOPED_TRACE(path.string() + " " + increment);
            sp::pipeline::PipelineOptions base;
            base.machine.increment = increment;
            const auto o = sp::pipeline::optionsForExport(base, sp::pipeline::OutputFormat::Fanuc, -1);
            auto r = sp::pipeline::runPipeline(path.string(), o);
            ASSERT_TRUE(r.ok());
            for (const char* mode : {"none", "hpcc", "aicc"}) {
                SCOPED_TRACE(mode);
                auto om = o;
                om.machine.fanucMode = mode;
                const auto out = sp::pipeline::renderOutput(*r, om, sp::pipeline::OutputFormat::Fanuc, -1);
                sp::exporting::FanucCheckOptions co;
                co.mode = om.dialectOptions().fanucMode;
                co.mmDecimals = om.writtenDecimals(false);
                co.inchDecimals = om.writtenDecimals(true);
                const auto check = sp::exporting::checkFanucProgram(out.text, co);
                for (std::size_t i = 0; i < check.findings.size() && i < 5; ++i)
                    ADD_FAILURE() << "line " << check.findings[i].line << ": " << check.findings[i].alarm << " "
                                  << check.findings[i].what;
                EXPECT_EQ(check.findings.size(), 0u);
                const bool modeWords = out.text.find("G05 P10000\n") != std::string::npos ||
                                       out.text.find("G05.1 Q1\n") != std::string::npos;
                EXPECT_EQ(modeWords, check.curves > 0 && std::string(mode) != "none");
                curves += check.curves;
                startsChecked += check.startsChecked;
                if (std::string(mode) != "hpcc")
                    continue;
                auto back = sp::gcode::readProgram(out.text, {});
                ASSERT_TRUE(back.ok()) << back.error().diagnostics.front().format();
                const auto v = sp::pipeline::comparePaths(r->program, *back, o.tolerance);
                EXPECT_TRUE(v.within(o.tolerance)) << v.maxDistance() << " " << v.axisProblem;
            }
        }
    std::printf("fanuc checker: %zu curves, %zu of them with their start checked (PS1009)\n", curves, startsChecked);
    EXPECT_GT(curves, 0u) << "the corpus has curves to check";
    EXPECT_GT(startsChecked, 0u);
}

#include "tests/core/extrusion_check.h"

// The prints of the corpus (gcode_printer_* and printer_*), fitted with their E in the printer
// dialects: wherever the export goes, it has extruded what the program has there (at its written
// decimals). (That each reads back within the tolerance is formats_read_back_on_the_corpus'.)
TEST(Corpus, PrintsKeepEveryLayersExtrusion)
{
    std::vector<fs::path> prints;
    std::error_code ec;
    if (fs::is_directory(testdataDir(), ec))
        for (const auto& caseDir : fs::directory_iterator(testdataDir())) {
            const std::string name = caseDir.path().filename().string();
            if (caseDir.is_directory() && (name.rfind("printer_", 0) == 0 || name.rfind("gcode_printer_", 0) == 0))
                for (const auto& f : fs::directory_iterator(caseDir.path()))
                    if (f.path().extension() == ".gcode")
                        prints.push_back(f.path());
        }
    if (prints.empty())
        GTEST_SKIP() << "no prints at " << testdataDir();
    std::sort(prints.begin(), prints.end());
    for (const auto& path : prints)
        for (auto dialect : {sp::exporting::GcodeDialect::RepRapFirmware, sp::exporting::GcodeDialect::Marlin}) {
            const auto format = sp::pipeline::formatOf(dialect);
            SCOPED_TRACE(path.string() + " " + sp::pipeline::outputFormatName(format));
            const auto o = sp::pipeline::optionsForExport({}, format, -1);
            auto r = sp::pipeline::runPipeline(path.string(), o);
            ASSERT_TRUE(r.ok());
            const auto out = sp::pipeline::renderOutput(*r, o, format, -1);
            // At every point the export passes through, the filament extruded so far is the
            // program's there: every layer's, and a spiral's every turn.
            EXPECT_EQ(sp::test::filamentMismatches(r->program.text, out.text), 0u);
            const auto want = sp::test::extrusionByLayer(r->program.text);
            std::printf("%-20s %-15s %6zu -> %6zu blocks (%zu arcs), %zu layers\n", path.filename().string().c_str(),
                        sp::pipeline::outputFormatName(format), r->programStats.motionBlocks, out.blocks,
                        out.blocksBy.arc, want.size());
        }
}

#include "tests/support/reachability.h"

// On real data the closed-form planner is the time optimum: a stretch of the bear's fitted path
// (blended, so no stops inside it) against the reachability oracle. The pieces are joined in one
// parameter whose speed is continuous at the joins, as the oracle's state x = u̇² needs.
TEST(Corpus, BearPlanMatchesTheOracle)
{
    const fs::path bear = testdataDir() / "gcode_camotics_bear" / "bear.nc";
    if (!fs::exists(bear))
        GTEST_SKIP() << "no bear program at " << bear;
    sp::pipeline::PipelineOptions o;
    o.machine.acceleration = {2000, 2000, 1000};
    o.machine.maxFeed = 10000.0 / 60.0;
    o.machine.chordError = 0.0;
    o.machine.velocity = {1e4, 1e4, 1e4};
    o.ignoreProgramFeed = true;
    auto r = sp::pipeline::runPipeline(bear.string(), o);
    ASSERT_TRUE(r.ok());
    for (const auto& [a, b] : {std::pair<std::size_t, std::size_t>{30, 60}, {60, 130}}) {
        SCOPED_TRACE(a);
        ASSERT_LT(b, r->plan.pieces.size());
        std::vector<sp::planning::PathPiece> ps(r->plan.pieces.begin() + a, r->plan.pieces.begin() + b);
        for (auto& p : ps)
            EXPECT_FALSE(p.rapid);
        for (std::size_t k = 1; k < ps.size(); ++k)
            ASSERT_FALSE(ps[k].stopBefore);
        ps[0].stopBefore = true;
        auto plan = sp::planning::planPieces(ps, sp::planning::speedBounds(o.machine));
        ASSERT_TRUE(plan.ok());
        const std::size_t n = ps.size();
        std::vector<double> h(n, 1.0), start(n + 1, 0.0);
        for (std::size_t k = 0; k + 1 < n; ++k) {
            sp::geometry::Vec3 a1, a2, b1, b2;
            ps[k].derivatives(1.0, a1, a2);
            ps[k + 1].derivatives(0.0, b1, b2);
            h[k + 1] = h[k] * b1.norm() / a1.norm();
        }
        for (std::size_t k = 0; k < n; ++k)
            start[k + 1] = start[k] + h[k];
        sp::planning::ReachabilityProblem rp;
        rp.sidedDerivatives = [&](double U, int side, sp::geometry::Vec3& d1, sp::geometry::Vec3& d2) {
            std::size_t k = 0;
            while (k + 1 < n && (side < 0 ? U > start[k + 1] : U >= start[k + 1]))
                ++k;
            const double u = std::clamp((U - start[k]) / h[k], 0.0, 1.0);
            ps[k].derivatives(u, d1, d2);
            d1 /= h[k];
            d2 /= h[k] * h[k];
        };
        rp.derivatives = [&](double U, sp::geometry::Vec3& d1, sp::geometry::Vec3& d2) {
            rp.sidedDerivatives(U, 1, d1, d2);
        };
        for (std::size_t k = 1; k < n; ++k)
            rp.breaks.push_back(start[k]);
        rp.u0 = 0.0;
        rp.u1 = start[n];
        rp.steps = 40000;
        rp.acceleration = o.machine.acceleration;
        rp.feed = o.machine.maxFeed;
        auto oracle = sp::planning::planByReachability(rp);
        ASSERT_TRUE(oracle.ok()) << oracle.error().message;
        // The oracle converges from above: the planner may not be slower than it, nor faster
        // by more than the oracle's own discretisation.
        EXPECT_LE(plan->time, oracle->time * (1 + 1e-6));
        EXPECT_GE(plan->time, oracle->time * (1 - 1e-3));
        std::printf("[ ORACLE   ] bear pieces %zu-%zu: planner %.6f s, oracle %.6f s\n", a, b, plan->time,
                    oracle->time);
    }
}

// The stream's closed forms (a parabola in time for the control axis of an integration curve,
// arc length at the feed) put every setpoint where Newton's method on the planned t(u) puts
// it: compared on every corpus program's plan at two machines.
TEST(Corpus, ClosedFormStreamEqualsTheGeneralTimeLaw)
{
    const auto programs = corpusPrograms();
    if (programs.empty())
        GTEST_SKIP() << "no G-code corpus at " << testdataDir();
    for (int machine = 0; machine < 2; ++machine) {
        sp::pipeline::PipelineOptions o;
        if (machine == 1) {
            o.machine.acceleration = {2000, 2000, 1000};
            o.machine.maxFeed = 10000.0 / 60.0;
            o.machine.chordError = 0.0;
            o.ignoreProgramFeed = true;
        }
        for (const auto& path : programs) {
            SCOPED_TRACE(path.string() + (machine ? " at F10000" : ""));
            auto r = sp::pipeline::runPipeline(path.string(), o);
            ASSERT_TRUE(r.ok());
            sp::interpolation::SetpointStream fast(r->plan, o.machine.period);
            sp::interpolation::SetpointStream general(r->plan, o.machine.period, false);
            sp::interpolation::Setpoint a, b;
            double worst = 0.0, worstT = 0.0;
            std::size_t n = 0;
            while (fast.next(a)) {
                ASSERT_TRUE(general.next(b));
                const double d = (a.position - b.position).norm();
                if (d > worst) {
                    worst = d;
                    worstT = a.t;
                }
                ++n;
            }
            EXPECT_FALSE(general.next(b));
            EXPECT_EQ(n, fast.count());
            // A hundredth of the last digit a G-code output writes; the closed form is worst
            // next to a zero of the control axis's velocity, where H(u) has a double root.
            EXPECT_LE(worst, 1e-6) << "at t = " << worstT;
            std::printf("%-24s %s setpoints %8zu  largest difference %.2e mm (t = %.3f s)\n", path.filename().string().c_str(), machine ? "F10000" : "own F ", n, worst, worstT);
        }
    }
}
