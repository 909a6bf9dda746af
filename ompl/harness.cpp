// One OMPL planning run on a FlyCrane scene, set up as an OMPL user would, scored by flycrane's
// own metric code through the C bridge (ompl/bridge). Prints one CSV line:
//
//   planner,scene,seed,solved,time_s,nodes,waypoints,mechanical_work,avg_cost,max_cost,
//   integral_cost,length
//
// With --first, two columns more: first_time_s,first_mechanical_work (when the first path was
// found, s after solve() began, and its MW by our metric; the final path's for the planners
// that stop at their first path; nan for an anytime planner that reports no intermediate
// solutions, OMPL 2.0's ATRRT).
//
// Usage: harness SCENE.toml PLANNER SEED TIME_LIMIT_S [--header] [--first]
//        harness SCENE.toml --check          (the quaternion conversion against flycrane's R)
//        harness SCENE.toml --score FILE     (flycrane's metrics of a path of 9-number rows)
// PLANNER: cost-aware, stopping at the first path: trrt | bitrrt; feasibility planners
// (validity only, stopping at the first path): rrt | rrtconnect | biest | stride | kpiece1 |
// bkpiece1; anytime (runs to the limit): rrtstar; built against OMPL 2 (make harness-ompl2),
// also trrtstar | atrrt (anytime). The planner column reads ompl-PLANNER, or ompl2-PLANNER
// from the OMPL 2 build.
//
// The setup (see ompl/README.md):
// - State space: SE3StateSpace (position bounded by the scene's box; orientation a unit
//   quaternion, unbounded: OMPL's SO3 has no bounds) x RealVectorStateSpace(3) for
//   alpha16, alpha23, alpha45 (bounded by the scene's alpha range). OMPL's default distance
//   (|dp| + quaternion arc + |d alpha|, weights 1) and default motion-check resolution.
// - Default projection (KPIECE1, BKPIECE1 and STRIDE need one; OMPL 1.5 gives a compound space
//   none, and they throw without it): the platform's position (x, y, z), cells of 1/20 of the
//   scene's box per axis, the rule of OMPL's own SE3 and RealVector default projections
//   (magic::PROJECTION_DIMENSION_SPLITS).
// - Orientation: q = qz(phi) qy(theta) qz(sigma - phi), the quaternion of flycrane's
//   R = Rz(phi) Ry(theta) Rz(sigma - phi); back through the rotation matrix with flycrane's
//   canonical tilt-and-torsion (TiltTorsion::from_rotation).
// - Validity: fc_valid (statics + bounds, tilt cap and torsion range included, + collision).
// - Objective: MechanicalWorkOptimizationObjective (OMPL's default path-length weight 1e-5)
//   with stateCost = fc_cost, our c(q). TRRT, BiTRRT and RRT* use it; the feasibility
//   planners ignore it.
// - Planner parameters: OMPL's defaults, except range = the scene's step (delta). The anytime
//   planners (RRT*, and OMPL 2's TRRT* and AT-RRT) run to the time limit: the objective's
//   cost threshold stays OMPL's default, which no path reaches.
// - Time: the wall time of solve() only (setup and scene loading excluded, as for flycrane's
//   own time_s).
#include "bridge/flycrane_bridge.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/tools/config/MagicConstants.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#if OMPL_MAJOR_VERSION >= 2
#include <ompl/geometric/planners/rrt/ATRRT.h>
#include <ompl/geometric/planners/rrt/TRRTstar.h>
#endif

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// flycrane's TiltTorsion::from_rotation (crates/flycrane-core/src/model/tilt_torsion.rs), line for line.
double wrap_angle(double a) {
  const double two_pi = 2.0 * M_PI;
  double w = std::fmod(a, two_pi);
  if (w < 0.0) w += two_pi;
  if (w > M_PI) w -= two_pi;
  return w;
}

void tilt_torsion_from_rotation(const Eigen::Matrix3d &r, double out[3]) {
  const double cos_theta = std::min(1.0, std::max(-1.0, r(2, 2)));
  const double sin_theta = std::sqrt(r(0, 2) * r(0, 2) + r(1, 2) * r(1, 2));
  const double theta = std::atan2(sin_theta, cos_theta);
  if (sin_theta < 1e-12) {
    const double sigma = cos_theta > 0.0 ? std::atan2(r(1, 0), r(0, 0)) : std::atan2(r(0, 1), -r(0, 0));
    out[0] = 0.0;
    out[1] = theta;
    out[2] = wrap_angle(sigma);
    return;
  }
  const double phi = std::atan2(r(1, 2), r(0, 2));
  const double gamma = std::atan2(r(2, 1), -r(2, 0));
  out[0] = phi;
  out[1] = theta;
  out[2] = wrap_angle(phi + gamma);
}

// R = Rz(phi) Ry(theta) Rz(sigma - phi) as a quaternion.
Eigen::Quaterniond quaternion_of(double phi, double theta, double sigma) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(sigma - phi, Eigen::Vector3d::UnitZ()));
}

const ob::SE3StateSpace::StateType *se3_of(const ob::State *s) {
  return s->as<ob::CompoundState>()->as<ob::SE3StateSpace::StateType>(0);
}
const ob::RealVectorStateSpace::StateType *alpha_of(const ob::State *s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1);
}

// The platform's position (x, y, z of the SE3 part), the default projection of the compound
// space: the grid of KPIECE1 and BKPIECE1 and the projected space of STRIDE. Cells: the
// scene's box split 20 ways per axis (magic::PROJECTION_DIMENSION_SPLITS), as OMPL's own SE3
// and RealVector default projections split their bounds.
class PlatformPosition : public ob::ProjectionEvaluator {
 public:
  explicit PlatformPosition(const ob::StateSpace *space) : ob::ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override {
    bounds_ = space_->as<ob::CompoundStateSpace>()->getSubspace(0)->as<ob::SE3StateSpace>()->getBounds();
    cellSizes_.resize(3);
    for (int k = 0; k < 3; ++k)
      cellSizes_[k] = (bounds_.high[k] - bounds_.low[k]) / ompl::magic::PROJECTION_DIMENSION_SPLITS;
  }
  void project(const ob::State *s, Eigen::Ref<Eigen::VectorXd> out) const override {
    const auto *se3 = se3_of(s);
    out << se3->getX(), se3->getY(), se3->getZ();
  }
};

// OMPL state -> flycrane's nine numbers.
void to_q9(const ob::State *s, double q[9]) {
  const auto *se3 = se3_of(s);
  const auto &rot = se3->rotation();
  Eigen::Quaterniond quat(rot.w, rot.x, rot.y, rot.z);
  quat.normalize();
  q[0] = se3->getX();
  q[1] = se3->getY();
  q[2] = se3->getZ();
  tilt_torsion_from_rotation(quat.toRotationMatrix(), q + 3);
  const auto *a = alpha_of(s);
  for (int k = 0; k < 3; ++k) q[6 + k] = a->values[k];
}

// flycrane's nine numbers -> OMPL state.
void from_q9(const double q[9], ob::State *s) {
  auto *cs = s->as<ob::CompoundState>();
  auto *se3 = cs->as<ob::SE3StateSpace::StateType>(0);
  se3->setXYZ(q[0], q[1], q[2]);
  const Eigen::Quaterniond quat = quaternion_of(q[3], q[4], q[5]);
  se3->rotation().w = quat.w();
  se3->rotation().x = quat.x();
  se3->rotation().y = quat.y();
  se3->rotation().z = quat.z();
  auto *a = cs->as<ob::RealVectorStateSpace::StateType>(1);
  for (int k = 0; k < 3; ++k) a->values[k] = q[6 + k];
}

// The mechanical-work objective with our c(q) as the state cost.
class FlyCraneWork : public ob::MechanicalWorkOptimizationObjective {
 public:
  FlyCraneWork(const ob::SpaceInformationPtr &si, const FcScene *scene)
      : ob::MechanicalWorkOptimizationObjective(si), scene_(scene) {
    description_ = "FlyCrane mechanical work";
  }
  ob::Cost stateCost(const ob::State *s) const override {
    double q[9];
    to_q9(s, q);
    return ob::Cost(fc_cost(scene_, q));
  }

 private:
  const FcScene *scene_;
};

struct Problem {
  FcScene *scene = nullptr;
  std::string name;
  std::shared_ptr<ob::CompoundStateSpace> space;
  ~Problem() { fc_free(scene); }
};

std::unique_ptr<Problem> load(const char *path) {
  auto p = std::make_unique<Problem>();
  p->scene = fc_scene_load(path);
  if (!p->scene) {
    std::fprintf(stderr, "harness: %s\n", fc_last_error());
    std::exit(2);
  }
  char name[256];
  if (fc_name(p->scene, name, sizeof name) != 0) {
    std::fprintf(stderr, "harness: %s\n", fc_last_error());
    std::exit(2);
  }
  p->name = name;
  double b[13];
  if (fc_bounds(p->scene, b) != 0) {
    std::fprintf(stderr, "harness: %s\n", fc_last_error());
    std::exit(2);
  }
  auto se3 = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds pos(3);
  for (int k = 0; k < 3; ++k) {
    pos.setLow(k, b[k]);
    pos.setHigh(k, b[3 + k]);
  }
  se3->setBounds(pos);
  auto alpha = std::make_shared<ob::RealVectorStateSpace>(3);
  alpha->setBounds(b[11], b[12]);
  p->space = std::make_shared<ob::CompoundStateSpace>();
  p->space->addSubspace(se3, 1.0);
  p->space->addSubspace(alpha, 1.0);
  p->space->registerDefaultProjection(std::make_shared<PlatformPosition>(p->space.get()));
  return p;
}

// The quaternion conversion against flycrane's own rotation, and the round trip.
int check(const Problem &p) {
  ob::ScopedState<> s(p.space);
  double worst_r = 0.0, worst_back = 0.0;
  ompl::RNG rng(1);
  for (int i = 0; i < 10000; ++i) {
    double q[9] = {rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(0, 2),
                   rng.uniformReal(-M_PI, M_PI), rng.uniformReal(0, M_PI), rng.uniformReal(-M_PI, M_PI),
                   rng.uniformReal(0.5, 1.4), rng.uniformReal(0.5, 1.4), rng.uniformReal(0.5, 1.4)};
    if (i == 0) q[4] = 0.0;
    double r[9];
    if (fc_rotation(q, r) != 0) return 1;
    const Eigen::Matrix3d mine = quaternion_of(q[3], q[4], q[5]).toRotationMatrix();
    for (int k = 0; k < 9; ++k) worst_r = std::max(worst_r, std::fabs(mine(k / 3, k % 3) - r[k]));
    from_q9(q, s.get());
    double back[9], rb[9];
    to_q9(s.get(), back);
    fc_rotation(back, rb);
    for (int k = 0; k < 9; ++k) worst_back = std::max(worst_back, std::fabs(rb[k] - r[k]));
    for (int k : {0, 1, 2, 6, 7, 8}) worst_back = std::max(worst_back, std::fabs(back[k] - q[k]));
  }
  std::printf("quaternion vs flycrane R: max |dR| = %.3g; round trip: max |dR|, |dp|, |dalpha| = %.3g\n",
              worst_r, worst_back);
  double start[9], goal[9];
  fc_start(p.scene, start);
  fc_goal(p.scene, goal);
  ob::ScopedState<> a(p.space), g(p.space);
  from_q9(start, a.get());
  from_q9(goal, g.get());
  std::printf("start valid %d cost %.6g, goal valid %d cost %.6g; distance start-goal: ours %.4f m, OMPL's %.4f\n",
              fc_valid(p.scene, start), fc_cost(p.scene, start), fc_valid(p.scene, goal), fc_cost(p.scene, goal),
              fc_distance(p.scene, start, goal), p.space->distance(a.get(), g.get()));
  p.space->setup();  // computes the longest valid segment
  std::printf("OMPL %d.%d.%d: maximum extent %.4f, longest valid segment %.4f (SE3's R3 %.4f, SO3 %.4f, alpha %.4f)\n",
              OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION, p.space->getMaximumExtent(),
              p.space->getLongestValidSegmentLength(),
              p.space->getSubspace(0)->as<ob::CompoundStateSpace>()->getSubspace(0)->getLongestValidSegmentLength(),
              p.space->getSubspace(0)->as<ob::CompoundStateSpace>()->getSubspace(1)->getLongestValidSegmentLength(),
              p.space->getSubspace(1)->getLongestValidSegmentLength());
  const auto projection = p.space->getDefaultProjection();
  const auto &cells = projection->getCellSizes();
  std::printf("default projection: the platform's position, %u-D, cells %.4f x %.4f x %.4f m\n",
              projection->getDimension(), cells[0], cells[1], cells[2]);
  // How OMPL's distance compares with ours for single moves from the start (range = step).
  const char *moves[] = {"x + 0.3 m", "torsion + 10 deg", "tilt + 10 deg", "alpha16 + 10 deg"};
  for (int m = 0; m < 4; ++m) {
    double q[9];
    std::copy(start, start + 9, q);
    const double ten = 10.0 * M_PI / 180.0;
    if (m == 0) q[0] += 0.3;
    if (m == 1) q[5] += ten;
    if (m == 2) q[4] += ten;
    if (m == 3) q[6] += ten;
    ob::ScopedState<> b(p.space);
    from_q9(q, b.get());
    std::printf("  %-17s ours %.4f m, OMPL's %.4f\n", moves[m], fc_distance(p.scene, start, q),
                p.space->distance(a.get(), b.get()));
  }
  return worst_r < 1e-9 && worst_back < 1e-9 ? 0 : 1;
}

// The metrics of the path in FILE (nine numbers per configuration, m and rad, whitespace
// separated), as the harness scores OMPL's paths: for checking it against `flycrane plan`.
int score(const Problem &p, const char *file) {
  std::FILE *f = std::fopen(file, "r");
  if (!f) {
    std::fprintf(stderr, "harness: cannot read %s\n", file);
    return 2;
  }
  std::vector<double> states;
  double v;
  while (std::fscanf(f, "%lf", &v) == 1) states.push_back(v);
  std::fclose(f);
  double m[5];
  if (states.size() % 9 != 0 || fc_path_metrics(p.scene, states.data(), states.size() / 9, m) != 0) {
    std::fprintf(stderr, "harness: bad path in %s\n", file);
    return 2;
  }
  std::printf("waypoints %zu, MW %.10g, avgC %.10g, maxC %.10g, IC %.10g, length %.10g\n", states.size() / 9, m[2],
              m[0], m[1], m[3], m[4]);
  return 0;
}

// Planner P on si with OMPL's defaults but its range.
template <class P>
ob::PlannerPtr with_range(const ob::SpaceInformationPtr &si, double range) {
  auto planner = std::make_shared<P>(si);
  planner->setRange(range);
  return planner;
}

// The planner NAME with OMPL's defaults but the range (our delta); null for an unknown name.
// TRRT and BiTRRT climb by the objective's state cost and stop at their first path, as do the
// feasibility planners (RRT, RRTConnect, BiEST, STRIDE, KPIECE1, BKPIECE1), which look at
// validity only; the last three grow over the default projection (PlatformPosition). RRT*:
// minimising the same objective (mechanical work + 1e-5 x length, OMPL's default weight, as
// ours), k-nearest, rewire factor 1.1. OMPL 2's T-RRT* (Devaurs et al.): RRT*'s rewiring
// behind T-RRT's transition test; its AT-RRT: T-RRT, then useful cycles added to its graph
// once a path exists (it reports no intermediate solutions, so its first path's time is
// unknown). The three run to the limit.
ob::PlannerPtr make_planner(const std::string &name, const ob::SpaceInformationPtr &si, double step) {
  if (name == "trrt") return with_range<og::TRRT>(si, step);
  if (name == "bitrrt") return with_range<og::BiTRRT>(si, step);
  if (name == "rrt") return with_range<og::RRT>(si, step);
  if (name == "rrtconnect") return with_range<og::RRTConnect>(si, step);
  if (name == "biest") return with_range<og::BiEST>(si, step);
  if (name == "stride") return with_range<og::STRIDE>(si, step);
  if (name == "kpiece1") return with_range<og::KPIECE1>(si, step);
  if (name == "bkpiece1") return with_range<og::BKPIECE1>(si, step);
  if (name == "rrtstar") return with_range<og::RRTstar>(si, step);
#if OMPL_MAJOR_VERSION >= 2
  if (name == "trrtstar") {
    // OMPL 2.0.1's TRRTstar keeps its temperature change factor as exp(factor) (the setter),
    // but initialises the member to the bare 0.1 (TRRTstar.h: tempChangeFactor_{.1}); each
    // failed transition test then divides the temperature by 10 instead of raising it by
    // 10.5%, and it soon rejects every climb. The setter, with the default its documentation
    // gives (and TRRT's constructor applies), restores TRRT's behaviour.
    auto t = std::make_shared<og::TRRTstar>(si);
    t->setRange(step);
    t->setTempChangeFactor(0.1);
    return t;
  }
  if (name == "atrrt") return with_range<og::ATRRT>(si, step);
#endif
  return nullptr;
}

// One run's arguments: SCENE PLANNER SEED TIME_LIMIT_S [--header] [--first].
struct RunArgs {
  const char *scene = nullptr;
  std::string planner;
  unsigned long seed = 0;
  double limit_s = 0.0;
  bool header = false, first_columns = false;
};

int usage() {
  std::fprintf(stderr, "usage: harness SCENE.toml PLANNER SEED TIME_LIMIT_S [--header] [--first]\n"
                       "       harness SCENE.toml --check\n"
                       "       harness SCENE.toml --score FILE\n"
                       "PLANNER: trrt|bitrrt|rrt|rrtconnect|biest|stride|kpiece1|bkpiece1|rrtstar%s\n",
               OMPL_MAJOR_VERSION >= 2 ? "|trrtstar|atrrt" : "");
  return 2;
}

// False, having said why, where an argument is bad.
bool parse_run(int argc, char **argv, RunArgs &r) {
  r.scene = argv[1];
  r.planner = argv[2];
  char *end = nullptr;
  r.seed = std::strtoul(argv[3], &end, 10);
  if (*end) {
    std::fprintf(stderr, "harness: bad seed %s\n", argv[3]);
    return false;
  }
  r.limit_s = std::strtod(argv[4], &end);
  if (*end || !(r.limit_s > 0)) {
    std::fprintf(stderr, "harness: bad time limit %s\n", argv[4]);
    return false;
  }
  for (int k = 5; k < argc; ++k) {
    const std::string flag = argv[k];
    if (flag == "--header") {
      r.header = true;
    } else if (flag == "--first") {
      r.first_columns = true;
    } else {
      std::fprintf(stderr, "harness: unknown flag %s\n", argv[k]);
      return false;
    }
  }
  return true;
}

// The scene's validity, start, goal and objective on ss.
void set_problem(og::SimpleSetup &ss, const Problem &p) {
  const FcScene *scene = p.scene;
  ss.setStateValidityChecker([scene](const ob::State *s) {
    double q[9];
    to_q9(s, q);
    return fc_valid(scene, q) == 1;
  });
  double start[9], goal[9];
  fc_start(scene, start);
  fc_goal(scene, goal);
  ob::ScopedState<> a(p.space), g(p.space);
  from_q9(start, a.get());
  from_q9(goal, g.get());
  ss.setStartAndGoalStates(a, g);
  ss.setOptimizationObjective(std::make_shared<FlyCraneWork>(ss.getSpaceInformation(), scene));
}

// The first path of a planner that reports its improvements (RRT*, TRRT*): when (s after t0),
// and its states, start to goal, nine numbers each. OMPL hands over the states strictly
// between the start and the goal, goal first.
struct FirstPath {
  std::chrono::steady_clock::time_point t0;
  double time_s = NAN;
  std::vector<double> states;

  void listen(ob::ProblemDefinition &pdef, const FcScene *scene) {
    pdef.setIntermediateSolutionCallback(
        [this, scene](const ob::Planner *, const std::vector<const ob::State *> &between, const ob::Cost &) {
          if (!states.empty()) return;
          time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          double q[9];
          fc_start(scene, q);
          states.assign(q, q + 9);
          for (auto it = between.rbegin(); it != between.rend(); ++it) {
            to_q9(*it, q);
            states.insert(states.end(), q, q + 9);
          }
          fc_goal(scene, q);
          states.insert(states.end(), q, q + 9);
        });
  }
};

// The solution path as planned (no simplification), start first, nine numbers per state.
std::vector<double> solution_states(og::SimpleSetup &ss, const std::string &planner_name) {
  og::PathGeometric path = ss.getSolutionPath();
  // OMPL 2.0.1's ATRRT hands its path over goal first (ATRRT.cpp appends the start-to-goal
  // Dijkstra path back to front); scored that way, MW would count the climbs of the
  // reversed path. Turn such a path round, and say so.
  const auto si = ss.getSpaceInformation();
  const ob::State *a = ss.getProblemDefinition()->getStartState(0);
  const ob::State *g = ss.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
  const double eps = 1e-9;
  const size_t n = path.getStateCount();
  if (n > 1 && si->distance(path.getState(0), g) < eps && si->distance(path.getState(n - 1), a) < eps &&
      si->distance(a, g) > eps) {
    std::fprintf(stderr, "harness: %s's path runs from the goal to the start; reversed\n", planner_name.c_str());
    path.reverse();
  }
  std::vector<double> states(9 * n);
  for (size_t k = 0; k < n; ++k) to_q9(path.getState(k), &states[9 * k]);
  return states;
}

// The path's metrics by flycrane's code (m: avgC, maxC, MW, IC, length); on stderr, the first
// configuration of it that is invalid at flycrane's edge resolution, if any.
void score_path(const FcScene *scene, const std::vector<double> &states, double m[5]) {
  const size_t n = states.size() / 9;
  if (fc_path_metrics(scene, states.data(), n, m) != 0) std::fprintf(stderr, "harness: %s\n", fc_last_error());
  double bad[9];
  if (fc_first_invalid(scene, states.data(), n, bad) == 1) {
    const double deg = 180.0 / M_PI;
    std::fprintf(stderr,
                 "harness: the path holds an invalid configuration at flycrane's edge resolution; "
                 "flycrane inspect SCENE --config %.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                 bad[0], bad[1], bad[2], bad[3] * deg, bad[4] * deg, bad[5] * deg, bad[6] * deg, bad[7] * deg,
                 bad[8] * deg);
  }
}

// --first's two columns: a planner that stops at its first path, that path (time_s, final_mw);
// one that reported its first path, that one, scored like the final path; ATRRT reports none:
// unknown.
void print_first_columns(const std::string &planner_name, bool solved, double time_s, double final_mw,
                         const FirstPath &first, const FcScene *scene) {
  const bool anytime = planner_name == "rrtstar" || planner_name == "trrtstar" || planner_name == "atrrt";
  double first_time_s = NAN, first_mw = NAN;
  if (solved && !anytime) {
    first_time_s = time_s;
    first_mw = final_mw;
  } else if (solved && !first.states.empty()) {
    first_time_s = first.time_s;
    double fm[5];
    if (fc_path_metrics(scene, first.states.data(), first.states.size() / 9, fm) == 0) first_mw = fm[2];
  }
  std::printf(",%.6f,%.6g", first_time_s, first_mw);
}

}  // namespace

int main(int argc, char **argv) {
  if (argc == 3 && std::string(argv[2]) == "--check") return check(*load(argv[1]));
  if (argc == 4 && std::string(argv[2]) == "--score") return score(*load(argv[1]), argv[3]);
  if (argc < 5) return usage();
  RunArgs r;
  if (!parse_run(argc, argv, r)) return 2;
  if (r.header)
    std::printf("planner,scene,seed,solved,time_s,nodes,waypoints,mechanical_work,avg_cost,max_cost,"
                "integral_cost,length%s\n",
                r.first_columns ? ",first_time_s,first_mechanical_work" : "");

  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // Before any planner or sampler exists: every RNG made afterwards derives from this seed.
  ompl::RNG::setSeed(r.seed);

  auto p = load(r.scene);
  double settings[4];
  fc_planner_settings(p->scene, settings);
  og::SimpleSetup ss(p->space);
  set_problem(ss, *p);
  const ob::PlannerPtr planner = make_planner(r.planner, ss.getSpaceInformation(), settings[0]);
  if (!planner) {
    std::fprintf(stderr, "harness: unknown planner %s\n", r.planner.c_str());
    return 2;
  }
  ss.setPlanner(planner);
  ss.setup();
  FirstPath first;
  first.listen(*ss.getProblemDefinition(), p->scene);

  first.t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(r.limit_s));
  const double time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - first.t0).count();
  const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;

  ob::PlannerData data(ss.getSpaceInformation());
  planner->getPlannerData(data);
  double m[5] = {NAN, NAN, NAN, NAN, NAN};
  size_t waypoints = 0;
  if (solved) {
    const std::vector<double> states = solution_states(ss, r.planner);
    waypoints = states.size() / 9;
    score_path(p->scene, states, m);
  }
  std::printf("%s-%s,%s,%lu,%d,%.6f,%u,%zu,%.6g,%.6g,%.6g,%.6g,%.6g", OMPL_MAJOR_VERSION >= 2 ? "ompl2" : "ompl",
              r.planner.c_str(), p->name.c_str(), r.seed, solved ? 1 : 0, time_s, data.numVertices(), waypoints, m[2],
              m[0], m[1], m[3], m[4]);
  if (r.first_columns) print_first_columns(r.planner, solved, time_s, m[2], first, p->scene);
  std::printf("\n");
  return 0;
}
