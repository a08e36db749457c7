// Forward kinematics speed: articula's loop on a 6-joint arm (UR5, and PUMA 560), a 7-joint arm,
// a 1000-link chain and a 60-link humanoid-like tree, every case computing ALL link poses; and
// Orocos KDL's ChainFkSolverPos_recursive on the same serial mechanisms, both its end-pose-only
// call and its all-segments call.
//
// Every iteration nudges one joint value so that nothing can be hoisted out of the loop, and the
// "allocs" counter reports heap allocations per call, counted by the tests' replaced global
// operator new (support/counting_allocator.hpp: a relaxed atomic increment, negligible next to the
// work measured).
//
// Run: bench_kinematics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <random>
#include <string>
#include <vector>

#include "kinematics/dh.hpp"
#include "kinematics/figure.hpp"
#include "support/counting_allocator.hpp"
#include "support/robots.hpp"

namespace {

using namespace articula::kinematics;

using articula::test::allocationCount;
using articula::test::Convention;
using articula::test::deg;
using articula::test::figureFromTable;
using articula::test::TableRow;

// Universal Robots UR5 and PUMA 560 (standard and modified DH), as the tests have them.
const std::vector<TableRow> kUr5 = articula::test::ur5();
const std::vector<TableRow> kPuma = articula::test::puma560();

// A KUKA LBR iiwa 14-like 7-joint arm, standard DH.
const std::vector<TableRow> kIiwa7{
    {0.0, deg(-90), 0.36, 0.0, JointType::Revolute}, {0.0, deg(90), 0.0, 0.0, JointType::Revolute},
    {0.0, deg(90), 0.42, 0.0, JointType::Revolute},  {0.0, deg(-90), 0.0, 0.0, JointType::Revolute},
    {0.0, deg(-90), 0.4, 0.0, JointType::Revolute},  {0.0, deg(90), 0.0, 0.0, JointType::Revolute},
    {0.0, 0.0, 0.126, 0.0, JointType::Revolute}};

// A long chain with general rows (every placement a full rigid transform), seeded.
std::vector<TableRow> longChain(int joints) {
  std::mt19937_64 random(1000);
  std::uniform_real_distribution<double> length(-0.1, 0.1), angle(-3.0, 3.0);
  std::vector<TableRow> rows;
  for (int i = 0; i < joints; ++i) {
    const std::array<double, 4> r{length(random), angle(random), length(random), angle(random)};
    rows.push_back({r[0], r[1], r[2], r[3], JointType::Revolute});
  }
  return rows;
}

// 60 links: pelvis, 3 spine, neck and head, two arms of 20 (clavicle, shoulder x/y/z, elbow,
// forearm twist, wrist x/y, four fingers of three phalanges) and two legs of 7 (hip x/y/z, knee,
// ankle x/y, toe). Paired-joint style: offsets along the parent, axes on x, y or z, a few tilted.
Figure humanoid() {
  std::vector<LinkSpec> specs{{"pelvis", -1, {}, std::nullopt}};
  const auto add = [&](const std::string& name, int parent, const Eigen::Vector3d& offset,
                       const Eigen::Vector3d& axis) {
    const Eigen::Isometry3d X_PO{Eigen::Translation3d(offset)};
    const Eigen::Isometry3d X_CI{Eigen::Translation3d(0.0, 0.0, -0.02)};
    specs.push_back({name, parent, pairedJoint(X_PO, X_CI, axis.normalized(), JointType::Revolute),
                     std::nullopt});
    return static_cast<int>(specs.size()) - 1;
  };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  int spine = 0;
  for (int i = 0; i < 3; ++i)
    spine = add("spine" + std::to_string(i), spine, {0, 0, 0.12}, i == 1 ? x : y);
  const int neck = add("neck", spine, {0, 0, 0.15}, y);
  add("head", neck, {0, 0, 0.1}, z);
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "l_" : "r_";
    int arm = add(s + "clavicle", spine, {0, side * 0.05, 0.12}, x);
    arm = add(s + "shoulder_x", arm, {0, side * 0.15, 0}, x);
    arm = add(s + "shoulder_y", arm, {0, 0, 0}, y);
    arm = add(s + "shoulder_z", arm, {0, 0, 0}, z);
    arm = add(s + "elbow", arm, {0, side * 0.3, 0}, {0.1, 0.0, 1.0});
    arm = add(s + "forearm", arm, {0, side * 0.12, 0}, y);
    arm = add(s + "wrist_x", arm, {0, side * 0.13, 0}, x);
    const int wrist = add(s + "wrist_z", arm, {0, 0, 0}, z);
    for (int f = 0; f < 4; ++f) {
      int finger = wrist;
      for (int p = 0; p < 3; ++p) {
        finger = add(s + "finger" + std::to_string(f) + "_" + std::to_string(p), finger,
                     {0.02 * (f - 1.5), side * (p == 0 ? 0.08 : 0.03), 0}, {1.0, 0.0, 0.2});
      }
    }
  }
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "l_" : "r_";
    int leg = add(s + "hip_x", 0, {0, side * 0.1, -0.05}, x);
    leg = add(s + "hip_y", leg, {0, 0, 0}, y);
    leg = add(s + "hip_z", leg, {0, 0, 0}, z);
    leg = add(s + "knee", leg, {0, 0, -0.42}, y);
    leg = add(s + "ankle_y", leg, {0, 0, -0.4}, y);
    leg = add(s + "ankle_x", leg, {0, 0, 0}, x);
    add(s + "toe", leg, {0.12, 0, -0.06}, y);
  }
  return Figure(std::move(specs));
}

KDL::Chain kdlChain(const std::vector<TableRow>& rows) {
  KDL::Chain chain;
  for (const TableRow& r : rows) {
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r.a, r.alpha, r.d, r.theta)));
  }
  return chain;
}

std::vector<double> startConfiguration(int dof) {
  std::vector<double> q;
  for (int j = 0; j < dof; ++j) q.push_back(0.1 + 0.37 * j);
  return q;
}

// Alternating tiny steps keep q bounded and different on every iteration.
struct Nudge {
  size_t joint = 0;
  double step = 1e-7;
  void apply(double* q, size_t dof) {
    q[joint] += step;
    if (++joint == dof) {
      joint = 0;
      step = -step;
    }
  }
};

void reportAllocations(benchmark::State& state, long before) {
  state.counters["allocs"] =
      benchmark::Counter(double(allocationCount() - before), benchmark::Counter::kAvgIterations);
}

void articulaFk(benchmark::State& state, const Figure& figure) {
  std::vector<double> q = startConfiguration(figure.dof());
  std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()),
                                      Eigen::Isometry3d::Identity());
  const Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  Nudge nudge;
  const long before = allocationCount();
  for (auto _ : state) {
    nudge.apply(q.data(), q.size());
    benchmark::DoNotOptimize(q.data());
    forwardKinematics(figure, X_WR, q, X_WL);
    benchmark::DoNotOptimize(X_WL.data());
    benchmark::ClobberMemory();
  }
  reportAllocations(state, before);
  state.counters["links"] = figure.linkCount();
}

void kdlEndPose(benchmark::State& state, const KDL::Chain& chain) {
  KDL::ChainFkSolverPos_recursive solver(chain);
  const std::vector<double> start = startConfiguration(int(chain.getNrOfJoints()));
  KDL::JntArray q(chain.getNrOfJoints());
  for (unsigned j = 0; j < chain.getNrOfJoints(); ++j) q(j) = start[j];
  KDL::Frame X_WE;
  Nudge nudge;
  const long before = allocationCount();
  for (auto _ : state) {
    nudge.apply(q.data.data(), chain.getNrOfJoints());
    benchmark::DoNotOptimize(q.data.data());
    solver.JntToCart(q, X_WE);
    benchmark::DoNotOptimize(&X_WE);
    benchmark::ClobberMemory();
  }
  reportAllocations(state, before);
}

void kdlAllPoses(benchmark::State& state, const KDL::Chain& chain) {
  KDL::ChainFkSolverPos_recursive solver(chain);
  const std::vector<double> start = startConfiguration(int(chain.getNrOfJoints()));
  KDL::JntArray q(chain.getNrOfJoints());
  for (unsigned j = 0; j < chain.getNrOfJoints(); ++j) q(j) = start[j];
  std::vector<KDL::Frame> X_WL(chain.getNrOfSegments());
  Nudge nudge;
  const long before = allocationCount();
  for (auto _ : state) {
    nudge.apply(q.data.data(), chain.getNrOfJoints());
    benchmark::DoNotOptimize(q.data.data());
    solver.JntToCart(q, X_WL);
    benchmark::DoNotOptimize(X_WL.data());
    benchmark::ClobberMemory();
  }
  reportAllocations(state, before);
}

// The comparison is only fair if both compute the same thing: check the end poses agree.
void checkSameMechanism(const std::vector<TableRow>& rows, const char* name) {
  const Figure figure = figureFromTable(rows, Convention::Standard);
  const KDL::Chain chain = kdlChain(rows);
  const std::vector<double> q = startConfiguration(figure.dof());
  std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()));
  forwardKinematics(figure, Eigen::Isometry3d::Identity(), q, X_WL);
  KDL::JntArray qKdl(chain.getNrOfJoints());
  for (unsigned j = 0; j < chain.getNrOfJoints(); ++j) qKdl(j) = q[j];
  KDL::Frame X_WE;
  KDL::ChainFkSolverPos_recursive(chain).JntToCart(qKdl, X_WE);
  double worst = 0.0;
  for (int r = 0; r < 3; ++r) {
    worst = std::max(worst, std::abs(X_WL.back().translation()[r] - X_WE.p(r)));
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(X_WL.back().linear()(r, c) - X_WE.M(r, c)));
  }
  if (!(worst < 1e-9)) {
    std::fprintf(stderr, "bench_kinematics: articula and KDL disagree on %s by %g\n", name, worst);
    std::exit(1);
  }
}

const Figure& ur5Figure() {
  static const Figure f = figureFromTable(kUr5, Convention::Standard);
  return f;
}
const Figure& pumaFigure() {
  static const Figure f = figureFromTable(kPuma, Convention::Modified);
  return f;
}
const Figure& iiwaFigure() {
  static const Figure f = figureFromTable(kIiwa7, Convention::Standard);
  return f;
}
const Figure& chainFigure() {
  static const Figure f = figureFromTable(longChain(999), Convention::Standard);
  return f;
}
const Figure& humanoidFigure() {
  static const Figure f = humanoid();
  return f;
}
const KDL::Chain& ur5Kdl() {
  static const KDL::Chain c = kdlChain(kUr5);
  return c;
}
const KDL::Chain& iiwaKdl() {
  static const KDL::Chain c = kdlChain(kIiwa7);
  return c;
}
const KDL::Chain& chainKdl() {
  static const KDL::Chain c = kdlChain(longChain(999));
  return c;
}

void BM_Articula_Ur5_AllPoses(benchmark::State& s) {
  articulaFk(s, ur5Figure());
}
void BM_Articula_Puma560_AllPoses(benchmark::State& s) {
  articulaFk(s, pumaFigure());
}
void BM_Articula_Iiwa7_AllPoses(benchmark::State& s) {
  articulaFk(s, iiwaFigure());
}
void BM_Articula_Chain1000_AllPoses(benchmark::State& s) {
  articulaFk(s, chainFigure());
}
void BM_Articula_Humanoid60_AllPoses(benchmark::State& s) {
  articulaFk(s, humanoidFigure());
}
void BM_Kdl_Ur5_EndPose(benchmark::State& s) {
  kdlEndPose(s, ur5Kdl());
}
void BM_Kdl_Ur5_AllPoses(benchmark::State& s) {
  kdlAllPoses(s, ur5Kdl());
}
void BM_Kdl_Iiwa7_EndPose(benchmark::State& s) {
  kdlEndPose(s, iiwaKdl());
}
void BM_Kdl_Iiwa7_AllPoses(benchmark::State& s) {
  kdlAllPoses(s, iiwaKdl());
}
void BM_Kdl_Chain1000_EndPose(benchmark::State& s) {
  kdlEndPose(s, chainKdl());
}
void BM_Kdl_Chain1000_AllPoses(benchmark::State& s) {
  kdlAllPoses(s, chainKdl());
}

BENCHMARK(BM_Articula_Ur5_AllPoses);
BENCHMARK(BM_Kdl_Ur5_EndPose);
BENCHMARK(BM_Kdl_Ur5_AllPoses);
BENCHMARK(BM_Articula_Puma560_AllPoses);
BENCHMARK(BM_Articula_Iiwa7_AllPoses);
BENCHMARK(BM_Kdl_Iiwa7_EndPose);
BENCHMARK(BM_Kdl_Iiwa7_AllPoses);
BENCHMARK(BM_Articula_Chain1000_AllPoses)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Kdl_Chain1000_EndPose)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Kdl_Chain1000_AllPoses)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Articula_Humanoid60_AllPoses);

}  // namespace

int main(int argc, char** argv) {
  checkSameMechanism(kUr5, "UR5");
  checkSameMechanism(kIiwa7, "the 7-joint arm");
  checkSameMechanism(longChain(999), "the 1000-link chain");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
