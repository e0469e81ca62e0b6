#include "core/planning/path_piece.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sp::planning;
using sp::fitting::FittedPath;
using sp::fitting::PathSegment;

namespace {
PathSegment lineSegment(const Vec3& a, const Vec3& b, double feed, bool rapid = false)
{
    PathSegment s;
    s.start = a;
    s.end = b;
    s.feed = feed;
    s.rapid = rapid;
    return s;
}
} // namespace

// The pieces of a path of lines: one per line, straight, capped by the block's feed or the
// machine's (rapids by the rapid feed), and a stop wherever the tangent turns or a rapid meets
// a feed move, not where a line goes on straight.
TEST(PathPiece, LinesBecomePiecesWithTheirFeedsAndStops)
{
    FittedPath path;
    path.segments.push_back(lineSegment({0, 0, 0}, {0, 0, 5}, 0.0, true));
    path.segments.push_back(lineSegment({0, 0, 5}, {10, 0, 5}, 20.0));
    path.segments.push_back(lineSegment({10, 0, 5}, {20, 0, 5}, 0.0));
    path.segments.push_back(lineSegment({20, 0, 5}, {20, 10, 5}, 500.0));
    sp::machine::MachineProfile m;
    m.maxFeed = 100.0;
    m.rapidFeed = 250.0;
    PlanOptions o;
    const std::vector<PathPiece> pieces = buildPieces(path, m, o);
    ASSERT_EQ(pieces.size(), 4u);
    EXPECT_EQ(pieces[0].feedCap, 250.0);
    EXPECT_EQ(pieces[1].feedCap, 20.0);
    EXPECT_EQ(pieces[2].feedCap, 100.0); // no feed: the machine's
    EXPECT_EQ(pieces[3].feedCap, 100.0); // above the machine's: the machine's
    EXPECT_TRUE(pieces[0].stopBefore);
    EXPECT_TRUE(pieces[1].stopBefore);   // rapid to feed
    EXPECT_FALSE(pieces[2].stopBefore);  // straight on
    EXPECT_TRUE(pieces[3].stopBefore);   // a 90° corner
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        EXPECT_TRUE(pieces[i].straight()) << i;
        EXPECT_EQ(pieces[i].segment, i);
        EXPECT_NEAR(pieces[i].length(), (path.segments[i].end - path.segments[i].start).norm(), 1e-12) << i;
    }
    o.ignoreProgramFeed = true;
    EXPECT_EQ(buildPieces(path, m, o)[1].feedCap, 100.0);
}

// A corner the controller blends (a polyline written for G64 P) is planned as a blend piece
// between the two lines, and the speed need not stop there.
TEST(PathPiece, ABlendedCornerGetsABlendPieceAndNoStop)
{
    FittedPath path;
    path.segments.push_back(lineSegment({0, 0, 0}, {10, 0, 0}, 50.0));
    path.segments.push_back(lineSegment({10, 0, 0}, {10, 10, 0}, 50.0));
    path.segments.back().blendIn = true;
    const sp::machine::MachineProfile m;
    PlanOptions o;
    o.controllerBlend = 0.01;
    const std::vector<PathPiece> pieces = buildPieces(path, m, o);
    ASSERT_EQ(pieces.size(), 3u);
    EXPECT_FALSE(pieces[1].straight());
    EXPECT_FALSE(pieces[1].stopBefore);
    EXPECT_FALSE(pieces[2].stopBefore);
    // The blend's control point is the corner, and it passes within the tolerance of it.
    EXPECT_NEAR((pieces[1].bz.p1 - Vec3(10, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_LE((pieces[1].bz.point(0.5) - Vec3(10, 0, 0)).norm(), 0.01 + 1e-12);
    o.controllerBlend = 0.0;
    const std::vector<PathPiece> stopping = buildPieces(path, m, o);
    ASSERT_EQ(stopping.size(), 2u);
    EXPECT_TRUE(stopping[1].stopBefore);
}
