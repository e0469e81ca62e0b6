#include "core/planning/switching_points.h"
#include "core/planning/vlc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace sp::planning;

namespace {
PathPiece span(const Vec3& a, const Vec3& b, const Vec3& c, double feed)
{
    PathPiece p;
    p.bz = {a, b, c};
    p.feedCap = feed;
    return p;
}
} // namespace

TEST(ConstantCap, IsTheFeedOnAnXyMoveWhateverTheZBound)
{
    // Z's bound (100 mm/s) is below the feed (166.7 mm/s), but an XY move never moves Z.
    SpeedBounds b;
    b.velocity = {250, 250, 100};
    b.chordError = 0.0;
    const double F = 10000.0 / 60.0;
    EXPECT_DOUBLE_EQ(constantCapSpeed(span({0, 0, 0}, {5, 0.2, 0}, {10, 0, 0}, F), b), F);
    EXPECT_DOUBLE_EQ(constantCapSpeed(span({0, 0, 0}, {5, 0, 0}, {10, 0, 0}, F), b), F);
}

TEST(ConstantCap, IsTheAxisBoundOnASteepLineAndNoneOnASteepCurve)
{
    SpeedBounds b;
    b.velocity = {250, 250, 100};
    b.chordError = 0.0;
    const double F = 10000.0 / 60.0;
    // A line: the cap is V_z/|dz| = 100/0.8 everywhere, as speedLimit() says.
    const PathPiece line = span({0, 0, 0}, {3, 0, -4}, {6, 0, -8}, F);
    const double v = constantCapSpeed(line, b);
    EXPECT_NEAR(v, 125.0, 1e-9);
    for (double u : {0.0, 0.3, 1.0}) {
        Vec3 d1, d2;
        line.derivatives(u, d1, d2);
        EXPECT_NEAR(speedLimit(d1, d2, b), v, 1e-9) << u;
    }
    // A curved span whose Z speed at the feed passes the bound: the cap varies along it.
    EXPECT_EQ(constantCapSpeed(span({0, 0, 0}, {3, 0, -4}, {8, 0, -5}, F), b), 0.0);
    // A tight span: at the feed its curvature asks more than the accelerations give.
    EXPECT_EQ(constantCapSpeed(span({0, 0, 0}, {0.1, 0.1, 0}, {0.2, 0, 0}, F), b), 0.0);
}

namespace {
// A corner's blend: legs of 0.05–0.5 mm meeting at a random angle at the origin, Z moving up
// to zScale as much as X and Y.
PathPiece blendLikeSpan(std::mt19937& rng, double zScale)
{
    std::uniform_real_distribution<double> U(-1, 1);
    PathPiece p;
    const Vec3 a(U(rng), U(rng), zScale * U(rng)), c(U(rng), U(rng), zScale * U(rng));
    const double s = 0.05 + 0.45 * (0.5 + 0.5 * U(rng));
    p.bz = {s * a, Vec3(0, 0, 0), s * c};
    return p;
}

// The changes of capFollowable() between 4,001 places of a span, each expected across one of
// its nodes (to that spacing); returns how many there were.
int expectFollowabilityChangesAtNodes(const PathPiece& p, const SpeedBounds& b, const std::vector<double>& nodes,
                                      int span)
{
    constexpr int kPlaces = 4000;
    int changes = 0;
    bool prev = capFollowable(p, 0.0, b);
    for (int q = 1; q <= kPlaces; ++q) {
        const double u0 = (q - 1.0) / kPlaces, u1 = static_cast<double>(q) / kPlaces;
        const bool ok = capFollowable(p, u1, b);
        if (ok != prev) {
            ++changes;
            const bool nodeBetween =
                std::any_of(nodes.begin(), nodes.end(), [&](double n) { return n >= u0 - 1e-9 && n <= u1 + 1e-9; });
            EXPECT_TRUE(nodeBetween) << "span " << span << ": followability changes in [" << u0 << ", " << u1
                                     << "] and no node is there";
        }
        prev = ok;
    }
    return changes;
}
} // namespace

// pieceNodes() promises a node wherever following the cap starts or stops being admissible;
// where the VLC is the cap it finds those places in closed form, so on blend-like spans at a
// high feed, where the VLC is the cap at every one of 4,001 places, capFollowable may change
// only across a node (to that spacing). Where a velocity cap binds, see the next test.
TEST(PieceNodes, FollowabilityOnTheVlcChangesOnlyAtNodes)
{
    std::mt19937 rng(8);
    SpeedBounds b;
    b.acceleration = Vec3(2000, 2000, 1000);
    b.period = 0.001;
    int changes = 0, spans = 0;
    for (int k = 0; k < 300; ++k) {
        PathPiece p = blendLikeSpan(rng, 0.2);
        p.feedCap = 10000.0 / 60.0;
        b.chordError = k % 2 ? 0.001 : 0.0;
        constexpr int kScan = 4000;
        bool onVlc = true;
        for (int q = 0; q <= kScan && onVlc; ++q) {
            Vec3 d1, d2;
            p.derivatives(static_cast<double>(q) / kScan, d1, d2);
            onVlc = velocityCapX(p.feedCap, d1, d2, b) > accelerationLimitX(d1, d2, b.acceleration);
        }
        if (!onVlc)
            continue;
        ++spans;
        changes += expectFollowabilityChangesAtNodes(p, b, pieceNodes(p, b), k);
    }
    std::printf("[ COUNT    ] %d spans on the VLC, %d changes of followability seen\n", spans, changes);
    EXPECT_GT(spans, 100);
    EXPECT_GT(changes, 50);
}

// Where the feed and an axis velocity bound are the cap on parts of a span and the VLC on the
// rest, pieceNodes() finds the changes of followability in closed form too (the feed's test is
// a quartic per axis, the axis bound's a cubic): on blend-like spans at feeds around their VLC,
// with a Z velocity bound below the feed, the nodes come in closed form on most of them, and
// there capFollowable may change only across a node (at 4,001 places). (pieceNodes() says
// whether all its nodes came in closed form; elsewhere a scan at 1/32 finds them.)
TEST(PieceNodes, FollowabilityUnderTheFeedAndAxisBoundsChangesOnlyAtNodes)
{
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> U(-1, 1);
    SpeedBounds b;
    b.acceleration = Vec3(2000, 2000, 1000);
    b.period = 0.001;
    int changes = 0, closedForm = 0, velocityBound = 0;
    constexpr int kSpans = 300;
    for (int k = 0; k < kSpans; ++k) {
        PathPiece p = blendLikeSpan(rng, 0.5);
        p.feedCap = 5.0 + 35.0 * (0.5 + 0.5 * U(rng));
        b.velocity = Vec3(1e9, 1e9, p.feedCap * (0.1 + 0.4 * (0.5 + 0.5 * U(rng))));
        b.chordError = k % 2 ? 0.001 : 0.0;
        std::vector<double> nodes;
        if (!pieceNodes(p, b, nodes))
            continue;
        ++closedForm;
        changes += expectFollowabilityChangesAtNodes(p, b, nodes, k);
        bool bound = false;
        for (int q = 0; q <= 100 && !bound; ++q) {
            Vec3 d1, d2;
            p.derivatives(q / 100.0, d1, d2);
            bound = velocityCapX(p.feedCap, d1, d2, b) < accelerationLimitX(d1, d2, b.acceleration);
        }
        velocityBound += bound;
    }
    std::printf("[ COUNT    ] %d of %d spans with nodes in closed form, %d of them with a velocity cap binding, "
                "%d changes of followability seen\n",
                closedForm, kSpans, velocityBound, changes);
    EXPECT_GT(closedForm, kSpans / 2);
    EXPECT_GT(velocityBound, kSpans / 4);
    EXPECT_GT(changes, 100);
}

// A span's nodes: its ends, the zeros of each axis velocity P_i' inside it and the curvature
// maximum (the vertex of its parabola). P = (0,0,0) (1,1,0) (3,0,0): qa = (1, −2, 0),
// qb = (2, 2, 0), so Y' = 2 − 4u is zero at u = 0.5 (X' = 2 + 2u at u = −1, outside), and the
// curvature is greatest at u = −qb·qa / (2|qa|²) = 0.2.
TEST(PieceNodes, AreTheEndsTheZerosOfEachAxisVelocityAndTheCurvatureMaximum)
{
    SpeedBounds b;
    b.acceleration = Vec3(2000, 2000, 1000);
    b.chordError = 0.0;
    const PathPiece p = span({0, 0, 0}, {1, 1, 0}, {3, 0, 0}, 1e6);
    const std::vector<double> nodes = pieceNodes(p, b);
    ASSERT_GE(nodes.size(), 4u);
    EXPECT_TRUE(std::is_sorted(nodes.begin(), nodes.end()));
    EXPECT_EQ(nodes.front(), 0.0);
    EXPECT_EQ(nodes.back(), 1.0);
    for (double want : {0.2, 0.5})
        EXPECT_TRUE(std::any_of(nodes.begin(), nodes.end(), [&](double u) { return std::abs(u - want) < 1e-12; }))
            << want;
    for (double u : nodes) {
        EXPECT_GE(u, 0.0);
        EXPECT_LE(u, 1.0);
    }
}

// An arc's nodes are at least every π/8 of its sweep and at each quarter turn, where one axis
// velocity is zero; its nodes are not all in closed form (a scan finds where the cap stops
// being followable).
TEST(PieceNodes, OnAnArcAtLeastEveryEighthOfAHalfTurn)
{
    constexpr double kPi = 3.14159265358979323846;
    SpeedBounds b;
    b.acceleration = Vec3(2000, 2000, 1000);
    PathPiece arc;
    arc.kind = PathPiece::Kind::Arc;
    arc.center = Vec3(0, 0, 0);
    arc.radius = 5.0;
    arc.theta0 = 0.1;
    arc.sweep = 3.0;
    arc.feedCap = 100.0;
    std::vector<double> nodes;
    EXPECT_FALSE(pieceNodes(arc, b, nodes));
    for (std::size_t i = 1; i < nodes.size(); ++i)
        EXPECT_LE((nodes[i] - nodes[i - 1]) * arc.sweep, kPi / 8.0 + 1e-12) << i;
    const double quarter = (kPi / 2.0 - arc.theta0) / arc.sweep; // θ = π/2: X' = 0
    EXPECT_TRUE(std::any_of(nodes.begin(), nodes.end(), [&](double u) { return std::abs(u - quarter) < 1e-12; }));
}
