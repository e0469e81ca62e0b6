#include "core/pipeline/pipeline.h"
#include "core/util/defaults.h"

#include "core/pipeline/render_output.h"

#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/util/tolerances.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <new>
#include <filesystem>
#include <cmath>
#include <limits>

namespace sp::pipeline {

namespace {
double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

double exportAllowance(int decimals, bool inch)
{
    const double digit = std::pow(10.0, -decimals) * (inch ? util::kMmPerInch : 1.0);
    return (0.5 * std::sqrt(3.0) + 0.25) * digit;
}

int PipelineOptions::writtenDecimals(bool inch) const
{
    if (representFor)
        return exporting::dialectDecimals(exporting::dialect(*representFor), dialectOptions(), exportDecimals, inch);
    return exportDecimals >= 0 ? exportDecimals : util::defaultDecimals(inch);
}

exporting::DialectOptions PipelineOptions::dialectOptions() const
{
    exporting::DialectOptions d;
    d.fanucMode = machine.fanucMode == "none"   ? exporting::FanucMode::None
                  : machine.fanucMode == "aicc" ? exporting::FanucMode::Aicc
                                                : exporting::FanucMode::Hpcc;
    d.increment = machine.increment == "IS-C" ? exporting::Increment::IsC : exporting::Increment::IsB;
    d.arcSegmentMm = machine.arcSegmentMm;
    return d;
}

fitting::FitOptions PipelineOptions::fitOptions() const
{
    fitting::FitOptions f;
    f.tolerance = tolerance;
    f.method = fitMethod;
    f.cornerBlend = cornerBlend;
    f.arcs = arcs;
    // Arcs in G18 and G19 (raster passes, whose arcs meet at an angle on every pass) only where
    // the budget lets arcs stop more than by default: with it they seldom pay, and trying them
    // takes the fit about three times as long on raster programs (the bear: 0.04 s to 0.11 s).
    const std::uint8_t planes = arcStopBudget > fitting::FitOptions::kDefaultArcStopBudget ? 7 : 1;
    f.arcPlanes = representFor ? exporting::dialect(*representFor).arcPlanes & planes : planes;
    f.arcStopBudget = arcStopBudget;
    f.extrusion = representFor && exporting::dialect(*representFor).carriesE;
    f.splineBlocks = !representFor || exporting::dialect(*representFor).curve != exporting::CurveBlock::None;
    // A printer's firmware blends the joins of arcs as of lines (its junction deviation): the
    // plan's stops at arc corners are no reason to keep a print's G1 blocks.
    if (arcStopBudget < 0.0)
        f.arcStopBudget = f.extrusion ? std::numeric_limits<double>::infinity() : fitting::FitOptions::kDefaultArcStopBudget;
    f.cornerTolerance = cornerTolerance;
    return f;
}

gcode::ReadOptions PipelineOptions::readOptions() const
{
    gcode::ReadOptions r;
    r.machine = machine;
    r.tools = tools;
    r.keepCompensation = keepCompensation;
    return r;
}

planning::PlanOptions PipelineOptions::planOptions() const
{
    planning::PlanOptions p;
    p.ignoreProgramFeed = ignoreProgramFeed;
    if (cornerBlend)
        p.controllerBlend = effectiveCornerTolerance();
    return p;
}

std::string PipelineOptions::validate() const
{
    std::string out;
    util::appendProblems(out, machine.validate());
    util::appendProblems(out, raster.validate());
    util::appendProblems(out, fitOptions().validate());
    return out;
}

util::Expected<OriginalPlans> planOriginalProgram(const PipelineResult& result, const PipelineOptions& options,
                                                  const util::CancelToken* cancel)
{
    const auto t0 = std::chrono::steady_clock::now();
    OriginalPlans out;
    out.cornerTolerance = options.effectiveCornerTolerance();
    // One path for both plans: the planner blends a join marked blendIn only where the
    // controller blend is set, so without it the same path stops at every corner (G61).
    const fitting::FittedPath path = originalPath(result.program, result.path, true);
    for (const bool blended : {false, true}) {
        planning::PlanOptions po = options.planOptions();
        po.controllerBlend = blended ? out.cornerTolerance : 0.0;
        auto plan = planning::planPath(path, options.machine, po, nullptr, cancel);
        if (!plan)
            return plan.takeError();
        (blended ? out.blendedCycle : out.exactStopCycle) = plan->time + result.programStats.dwellSeconds;
        (blended ? out.blendedStops : out.exactStopStops) = plan->stops;
        if (blended) {
            out.blendedPlan = std::make_shared<const planning::Plan>(std::move(plan).value());
            out.segmentMotions.reserve(path.segments.size());
            out.segmentIsLine.reserve(path.segments.size());
            for (const auto& seg : path.segments) {
                out.segmentMotions.emplace_back(seg.firstMotion, seg.lastMotion);
                out.segmentIsLine.push_back(seg.type == fitting::SegmentType::Line);
            }
        }
    }
    out.seconds = secondsSince(t0);
    return out;
}

namespace {

// Programmed feeds above the machine's maximum are planned at it: said once, at the first such
// move, with how many there are.
void warnFeedsAboveTheMachine(gcode::Program& program, double maxFeed)
{
    std::size_t above = 0, first = 0;
    for (std::size_t i = 0; i < program.motions.size(); ++i) {
        const gcode::Motion& m = program.motions[i];
        if (m.type != gcode::MotionType::Rapid && m.feed > maxFeed * (1.0 + 1e-9) && above++ == 0)
            first = i;
    }
    if (above == 0)
        return;
    const bool inch = program.blocks[program.motions[first].block].flags & gcode::kInchUnits;
    const double unit = inch ? util::kMmPerInch : 1.0;
    char text[256];
    std::snprintf(text, sizeof text,
                  "F%.10g %s/min is above the machine's maximum feed of %g %s/min: this and %zu more feed moves "
                  "are planned at the maximum (the controller caps them too)",
                  program.motions[first].feed * util::kSecondsPerMinute / unit, inch ? "in" : "mm",
                  maxFeed * util::kSecondsPerMinute / unit, inch ? "in" : "mm", above - 1);
    program.warnings.push_back({util::Diagnostic::Severity::Warning, program.path,
                                program.motionLine(first), 0, text});
    ++program.warningCount;
}

} // namespace

util::Expected<PipelineResult> runPipelineOnProgram(gcode::Program program,
                                                    const PipelineOptions& options,
                                                    const util::ProgressSink* progress,
                                                    const util::CancelToken* cancel)
{
    if (const std::string problems = options.validate(); !problems.empty())
        return util::makeError(util::ErrorCode::InvalidOptions, problems);
    PipelineResult result;
    result.program = std::move(program);
    result.programStats = gcode::computeStats(result.program);
    if (!options.ignoreProgramFeed)
        warnFeedsAboveTheMachine(result.program, options.machine.maxFeed);
    const auto t0 = std::chrono::steady_clock::now();
    fitting::FitOptions fo = options.fitOptions();
    if (options.exportDecimals >= 0 || options.exportDefaultDecimals) {
        const bool inch = result.program.units == gcode::Units::Inch;
        const int d = options.writtenDecimals(inch);
        const double allowance = exportAllowance(d, inch);
        if (!(allowance < 0.5 * fo.tolerance))
            return util::makeError(util::ErrorCode::InvalidOptions,
                                   "the output precision is too coarse for the tolerance");
        fo.tolerance -= allowance;
        if (fo.cornerTolerance > 0.0)
            fo.cornerTolerance = std::max(fo.cornerTolerance - allowance, 0.5 * fo.cornerTolerance);
    }
    auto fitted = fitting::fitProgram(result.program, options.machine, fo, progress, cancel,
                                      options.liveFitStats ? &options.liveFitStats : nullptr);
    if (!fitted)
        return fitted.takeError();
    result.path = std::move(fitted).value();
    if (options.representFor && exporting::dialect(*options.representFor).writesFit) {
        RepresentationOptions ro;
        ro.dialect = *options.representFor;
        ro.dialectOptions = options.dialectOptions();
        ro.precision = options.exportDecimals;
        ro.tolerance = fo.tolerance;
        ro.optimize = options.optimize;
        ro.plan = options.planOptions();
        ro.fullTolerance = options.tolerance;
        result.representation = chooseRepresentation(result.program, result.path, options.machine, ro);
    }
    result.fitSeconds = secondsSince(t0);
    const auto t1 = std::chrono::steady_clock::now();
    auto plan = planning::planPath(result.path, options.machine, options.planOptions(), progress, cancel);
    if (!plan)
        return plan.takeError();
    result.plan = std::move(plan).value();
    result.planSeconds = secondsSince(t1);
    result.plannedPieces = result.plan.pieces.size();
    if (options.checkSetpoints) {
        const auto t2 = std::chrono::steady_clock::now();
        interpolation::SetpointStream stream(result.plan, options.machine.period);
        interpolation::Setpoint s;
        for (std::size_t n = 0; stream.next(s); ++n)
            if ((n & 0xfffff) == 0 && cancel != nullptr && cancel->cancelled())
                return util::makeError(util::ErrorCode::Cancelled, "setpoint check cancelled");
        result.setpointCheck = stream.stats();
        result.checkSeconds = secondsSince(t2);
    }
    if (options.planOriginal) {
        auto original = planOriginalProgram(result, options, cancel);
        if (!original)
            return original.takeError();
        result.original = *original;
    }
    return result;
}

namespace {

/// A mesh made into its raster finishing program (the text a CAM system would write).
util::Expected<std::string> meshProgramText(const std::string& inputPath, const PipelineOptions& options,
                                            const util::ProgressSink* progress,
                                            const util::CancelToken* cancel, MeshRun& run)
{
    const auto ti = std::chrono::steady_clock::now();
    auto model = mesh::importMesh(inputPath, options.meshImport);
    if (!model)
        return model.takeError();
    run.importSeconds = secondsSince(ti);
    run.mesh = model->stats;
    auto toolpath = mesh::rasterToolpath(*model, options.raster, progress, cancel);
    if (!toolpath) {
        util::Error e = toolpath.takeError();
        if (e.code == util::ErrorCode::BadInput && e.diagnostics.empty()) // the file it is about, in a batch
            e.diagnostics.push_back({util::Diagnostic::Severity::Error, inputPath, 0, 0, e.message});
        return e;
    }
    run.points = toolpath->points;
    run.queries = toolpath->queries;
    run.toolpathSeconds = toolpath->seconds;
    run.cutter = options.raster.cutter.describe();
    run.passes = toolpath->rasterPasses;
    return mesh::writeProgram(*toolpath, options.raster, std::filesystem::path(inputPath).filename().string());
}

} // namespace

namespace {

util::Expected<PipelineResult> runPipelineUnguarded(const std::string& inputPath, const PipelineOptions& options,
                                                    const util::ProgressSink* progress,
                                                    const util::CancelToken* cancel)
{
    if (const std::string problems = options.validate(); !problems.empty())
        return util::makeError(util::ErrorCode::InvalidOptions, problems);
    const bool isMesh = mesh::isMeshFile(inputPath);
    MeshRun run;
    std::string meshText;
    if (isMesh) {
        auto text = meshProgramText(inputPath, options, progress, cancel, run);
        if (!text)
            return text.takeError();
        meshText = std::move(text).value();
    }
    const auto t0 = std::chrono::steady_clock::now();
    gcode::ReadOptions ro = options.readOptions();
    auto program = isMesh ? gcode::readProgram(std::move(meshText),
                                               [&] {
                                                   gcode::ReadOptions m = ro;
                                                   m.fileName = inputPath + " (generated toolpath)";
                                                   return m;
                                               }(),
                                               progress, cancel)
                          : gcode::readProgramFile(inputPath, ro, progress, cancel);
    if (!program) {
        if (isMesh && program.error().code != util::ErrorCode::Cancelled)
            return util::makeError(util::ErrorCode::Internal, "the generated toolpath does not read: " +
                                                                  program.error().message);
        return program.takeError();
    }
    if (isMesh)
        program->path = inputPath;
    const double readSeconds = secondsSince(t0);
    auto result = runPipelineOnProgram(std::move(program).value(), options, progress, cancel);
    if (result) {
        result->readSeconds = readSeconds;
        if (isMesh)
            result->meshRun = run;
    }
    return result;
}

} // namespace

util::Expected<PipelineResult> runPipeline(const std::string& inputPath,
                                           const PipelineOptions& options,
                                           const util::ProgressSink* progress,
                                           const util::CancelToken* cancel)
{
    // A run that needs more memory than there is fails as this file's error: a batch goes on
    // with its other files, and the window shows why.
    try {
        return runPipelineUnguarded(inputPath, options, progress, cancel);
    } catch (const std::bad_alloc&) {
        return util::makeError(util::ErrorCode::Internal, inputPath + ": not enough memory for this run",
                               {util::Diagnostic{util::Diagnostic::Severity::Error, inputPath, 0, 0,
                                                 "not enough memory for this run (a mesh scaled too large? "
                                                 "check --mesh-scale)"}});
    }
}

namespace {

using nlohmann::json;

json ratio(std::size_t num, std::size_t den)
{
    return den == 0 ? json(nullptr) : json(static_cast<double>(num) / static_cast<double>(den));
}

json reportInput(const PipelineResult& r)
{
    const auto& ps = r.programStats;
    return {
        {"path", r.program.path},
        {"lines", ps.lines},
        {"motion_blocks", ps.motionBlocks},
        {"g01_segments", ps.g01Segments},
        {"zero_length_g01", ps.zeroLengthG01},
        {"cutter_compensated_moves", ps.compensatedMoves},
        {"unknown_start_moves", ps.unknownStartMoves},
        {"rapids", ps.rapids},
        {"arcs", ps.arcs},
        {"points", r.path.stats.points},
        {"units", r.program.units == gcode::Units::Inch ? "inch" : "mm"},
        {"warnings", r.program.warningCount},
        {"seconds", r.readSeconds},
    };
}

/// The mesh and toolpath sections, for a mesh input.
void reportMesh(json& j, const MeshRun& m, const PipelineOptions& options)
{
    const auto& bb = m.mesh.bounds;
    j["mesh"] = {
        {"meshes", m.mesh.meshes},
        {"triangles", m.mesh.triangles},
        {"degenerate_skipped", m.mesh.degenerateSkipped},
        {"non_triangle_faces", m.mesh.nonTriangleFaces},
        {"bounds", {{"min", {bb.min.x(), bb.min.y(), bb.min.z()}}, {"max", {bb.max.x(), bb.max.y(), bb.max.z()}}}},
        {"scale", options.meshImport.scale},
        {"y_up", options.meshImport.yUp},
        {"seconds", m.importSeconds},
    };
    j["toolpath"] = {
        {"cutter", m.cutter},
        {"stepover_mm", options.raster.stepOver},
        {"angle_deg", options.raster.angleDeg},
        {"pattern", options.raster.pattern == mesh::RasterPattern::ZigZag ? "zigzag" : "oneway"},
        {"tolerance_mm", options.raster.chordTolerance},
        {"passes", m.passes},
        {"points", m.points},
        {"drop_cutter_queries", m.queries},
        {"seconds", m.toolpathSeconds},
    };
}

json reportFit(const PipelineResult& r, const PipelineOptions& options)
{
    const auto& ps = r.programStats;
    const auto& fs = r.path.stats;
    return {
        {"tolerance_mm", options.tolerance},
        {"method", options.fitMethod == fitting::FitMethod::Paper ? "paper" : "approximate"},
        {"alpha", options.machine.alpha},
        {"kappa_max_per_mm", fitting::kappaMax(options.machine)},
        {"break_length_mm", options.machine.breakLength},
        {"runs", fs.runs},
        {"splines", fs.splines},
        {"pieces", fs.pieces},
        {"lines", fs.lines},
        {"arcs", fs.arcs},
        {"arc_runs", fs.arcRuns},
        {"unfitted_g01", fs.unfittedG01},
        {"elements", fs.pieces + fs.lines + fs.arcs},
        {"breaking_points", fs.breakingPoints},
        {"breaking_points_by",
         {{"distance", fs.distanceBreaks}, {"curvature", fs.curvatureBreaks}, {"tolerance_guarantee", fs.guaranteeBreaks}}},
        {"feature_points", fs.featurePoints},
        {"corner_blend", options.cornerBlend},
        {"arc_fitting", options.arcs},
        {"corner_tolerance_mm", options.effectiveCornerTolerance()},
        {"c1_joins", fs.c1Joins},
        {"blended_corners", fs.blendedCorners},
        {"c0_joins", fs.c0Joins()},
        {"c0_joins_by",
         {{"blending_off", fs.c0Unblended},
          {"reversal", fs.c0Reversals},
          {"plunge", fs.c0Plunges},
          {"no_blend_within_tolerance", fs.c0NoBlend},
          {"arc_corner", fs.c0ArcCorners}}},
        {"compression_ratio", ratio(ps.g01Segments, fs.splines)},
        {"piece_compression_ratio", ratio(ps.g01Segments, fs.pieces)},
        {"element_compression_ratio", ratio(ps.g01Segments, fs.pieces + fs.lines + fs.arcs)},
        {"max_deviation_mm", fs.maxDeviation},
        {"douglas_peucker_segments", fs.douglasPeuckerSegments},
        {"elements_vs_douglas_peucker", ratio(fs.pieces + fs.lines + fs.arcs, fs.douglasPeuckerSegments)},
        {"seconds", r.fitSeconds},
    };
}

json reportPlan(const PipelineResult& r, const PipelineOptions& options)
{
    json plan = {
        {"cycle_time_s", cycleTime(r)},
        {"motion_time_s", r.plan.time},
        {"dwell_s", r.programStats.dwellSeconds},
        {"feed_time_s", r.plan.feedTime},
        {"stops", r.plan.stops},
        {"pieces", r.plannedPieces},
        {"interpolation_points", interpolation::setpointCount(r.plan, options.machine.period)},
        {"ignore_program_feed", options.ignoreProgramFeed},
        {"corner_model", options.cornerBlend ? "blend" : "stop"},
        {"corner_tolerance_mm", options.cornerBlend ? options.planOptions().controllerBlend : 0.0},
        {"seconds", r.planSeconds},
        {"passes",
         {{"steps", r.plan.passes.steps},
          {"backward_curves", r.plan.passes.backwardCurves},
          {"forward_curves", r.plan.passes.forwardCurves},
          {"steps_on_forward", r.plan.passes.stepsOnForward},
          {"steps_on_backward", r.plan.passes.stepsOnBackward},
          {"steps_on_cap", r.plan.passes.stepsOnCap},
          {"windows_replanned", r.plan.passes.windowsReplanned}}},
        {"machine", json::parse(machine::machineProfileToJson(options.machine))},
    };
    if (r.setpointCheck) {
        const auto& c = *r.setpointCheck;
        plan["setpoint_check"] = {
            {"points", c.points},
            {"duration_s", c.duration},
            {"max_axis_acc_ratio", c.maxAxisAccRatio},
            {"max_feed_ratio", c.maxFeedRatio},
            {"max_step_ratio", c.maxStepRatio},
            {"seconds", r.checkSeconds},
        };
    }
    return plan;
}

/// The output section, and for G-code the compression against the input and against
/// Douglas–Peucker's program.
void reportOutput(json& j, const PipelineResult& r, const OutputSummary& output)
{
    j["output"] = {{"path", output.path}, {"format", output.format}, {"bytes", output.bytes}};
    OutputFormat format = OutputFormat::Json;
    if (!parseOutputFormat(output.format, format) || !isGcodeFormat(format))
        return;
    j["output"]["blocks"] = output.blocks;
    j["output"]["z_fallback_splines"] = output.zFallbackSplines;
    j["output"]["knot_fallback_splines"] = output.knotFallbackSplines;
    j["output"]["splines_as_lines"] = output.splinesAsLines;
    j["output"]["blocks_by"] = {{"spline", output.blocksBy.spline},
                                {"arc", output.blocksBy.arc},
                                {"line", output.blocksBy.line},
                                {"passthrough", output.blocksBy.passthrough}};
    const Compression c = compression(r, output.blocks, output.bytes);
    j["compression"] = {{"block_ratio", ratio(c.inputBlocks, c.outputBlocks)},
                        {"douglas_peucker_blocks", c.douglasPeuckerBlocks},
                        {"block_ratio_vs_dp", ratio(c.douglasPeuckerBlocks, c.outputBlocks)},
                        {"byte_ratio", ratio(c.inputBytes, c.outputBytes)}};
}

} // namespace

std::string makeReport(const PipelineResult& r, const PipelineOptions& options, const OutputSummary* output)
{
    json j;
    j["splinepost_version"] = SPLINEPOST_VERSION;
    j["input"] = reportInput(r);
    if (r.meshRun)
        reportMesh(j, *r.meshRun, options);
    j["fit"] = reportFit(r, options);
    j["plan"] = reportPlan(r, options);
    if (output != nullptr && output->written)
        reportOutput(j, r, *output);
    if (r.representation) {
        const auto& rs = *r.representation;
        j["representation"] = {{"optimize", options.optimize == Optimize::Blocks ? "blocks" : "time"},
                               {"runs", rs.runs},
                               {"runs_as_polyline", rs.runsAsPolyline},
                               {"runs_as_linuxcnc_merge", rs.runsAsLinuxCncMerge},
                               {"fit_blocks", rs.fitBlocks},
                               {"polyline_blocks", rs.polylineBlocks},
                               {"chosen_blocks", rs.chosenBlocks}};
    }
    if (r.original) {
        const auto& o = *r.original;
        j["original_program"] = {
            {"exact_stop", {{"cycle_time_s", o.exactStopCycle}, {"stops", o.exactStopStops}}},
            {"blended", {{"cycle_time_s", o.blendedCycle}, {"stops", o.blendedStops}, {"corner_tolerance_mm", o.cornerTolerance}}},
            {"cycle_ratio_vs_exact_stop", o.exactStopCycle > 0.0 ? cycleTime(r) / o.exactStopCycle : 0.0},
            {"cycle_ratio_vs_blended", o.blendedCycle > 0.0 ? cycleTime(r) / o.blendedCycle : 0.0},
            {"seconds", o.seconds}};
    }
    if (output != nullptr && output->peakRssBytes > 0) {
        const std::size_t lines = r.programStats.lines;
        j["run"] = {{"peak_rss_bytes", output->peakRssBytes},
                    {"peak_rss_bytes_per_input_line",
                     lines ? static_cast<double>(output->peakRssBytes) / static_cast<double>(lines) : 0.0},
                    {"heap_huge_pages", output->heapHugePages},
                    {"seconds", runSeconds(r)}};
    }
    return j.dump(2) + "\n";
}

} // namespace sp::pipeline
