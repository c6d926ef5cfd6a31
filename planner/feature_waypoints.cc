#include "naobox/planner/feature_waypoints.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "naobox/planner/primitive_distance.h"
#include "naobox/robots/kinematics.h"

namespace naobox::planner {

std::vector<int> ExtractFeatureWaypoints(const std::vector<Eigen::VectorXd>& path,
                                         const MoveCheck& move_is_free) {
  std::vector<int> stack;
  if (path.empty()) return stack;
  int reference = static_cast<int>(path.size()) - 1;
  stack.push_back(reference);
  int last_free = -1;  // furthest-back waypoint reached from the reference so far
  for (int i = reference - 1; i >= 0;) {
    if (move_is_free(path[static_cast<size_t>(reference)], path[static_cast<size_t>(i)])) {
      last_free = i;
      --i;
      continue;
    }
    // Blocked: the last free one (or the blocked neighbour itself) is a feature.
    reference = last_free >= 0 ? last_free : i;
    stack.push_back(reference);
    last_free = -1;
    i = reference - 1;
  }
  if (stack.back() != 0) stack.push_back(0);
  std::reverse(stack.begin(), stack.end());
  return stack;
}

JointMoveChecker::JointMoveChecker(const robots::RobotModel& moving, const Eigen::Isometry3d& X_WB,
                                   CollisionScene* scene, std::vector<int> allowed_fixed_links,
                                   double resolution_rad, double clearance_m)
    : moving_(&moving),
      X_WB_(X_WB),
      scene_(scene),
      allowed_(std::move(allowed_fixed_links)),
      resolution_rad_(resolution_rad),
      clearance_m_(clearance_m),
      queries_(std::make_shared<long>(0)),
      cleared_(std::make_shared<ClearRegions>()) {
  std::vector<bool> posed(moving.links().size(), false);
  for (int link : scene->moving_links()) {
    // Reach from each joint up the chain: the link's shapes around its
    // origin, plus the joint offsets between (a bound for every configuration).
    double shapes = 0.0;
    for (const robots::Shape& s : moving.link(link).collisions) {
      shapes = std::max(shapes, s.X_LS.translation().norm() + WorldPrimitive::Place(s, s.X_LS).bounding_radius_m);
    }
    std::vector<Lever> levers;
    double chain = 0.0;
    for (int l = link; l > 0; l = moving.link(l).parent_link) {
      posed[static_cast<size_t>(l)] = true;
      const robots::Joint& j = moving.joint(moving.link(l).parent_joint);
      if (j.dof >= 0) {
        auto at = std::find(lever_dofs_.begin(), lever_dofs_.end(), j.dof);
        if (at == lever_dofs_.end()) at = lever_dofs_.insert(lever_dofs_.end(), j.dof);
        levers.push_back({j.dof, static_cast<int>(at - lever_dofs_.begin()), chain + shapes});
      }
      chain += j.X_PJ.translation().norm();
    }
    levers_.push_back(std::move(levers));
  }
  for (size_t l = 1; l < posed.size(); ++l) {
    if (posed[l]) posed_links_.push_back(static_cast<int>(l));
  }
}

namespace {
// Regions tested per sample after the hint, and of the latest ones: far
// fewer than a query costs. With a sample held in part queried for its
// other links alone, a miss costs less, and the fewest tests overall came
// with 2 and 3 (instructions per Table I plan, 1 to 6 of each tried).
constexpr size_t kRegionsTried = 2;
// Regions tried either side of the sample's fraction on the previous move.
constexpr size_t kNeighboursTried = 3;
// The regions are only kept for chains of at most this many dofs (an arm
// has 5, a leg 6): their lever dofs' values live on the stack.
constexpr size_t kMaxLeverDofs = 8;
// The share of a region's slack a link must still have at a sample for the
// region to stand for it there (HeldInPart).
constexpr double kKeptSlack = 0.5;
}  // namespace

// Regions of configurations known clear: around each centre (the lever
// dofs' values), link i may move up to slack[i].
struct JointMoveChecker::ClearRegions {
  std::vector<double> centres;  // lever_dofs_.size() per region
  std::vector<double> slack_m;  // levers_.size() per region
  size_t count = 0;
  size_t hint = 0;  // the region that cleared the latest sample
  // The regions that cleared (or were made at) the samples of the previous
  // move and of this one, by the sample's fraction s of its move: a move
  // from the same reference to the neighbouring waypoint passes them at
  // about the same s (where the hint's neighbours are often other moves').
  struct Used {
    double s;
    size_t region;
    bool operator<(const Used& o) const { return s < o.s; }
  };
  std::vector<Used> previous, current;
  // A move's buffers, kept between moves (a plan checks hundreds).
  robots::Kinematics kin;
  Eigen::VectorXd q;
  std::vector<double> per_sample_m, samples_per_m, query_slack_m;
  std::vector<double> left_m, candidate_left_m;
  std::vector<char> query, candidate_query;
};

int JointMoveChecker::Cleared(const Eigen::VectorXd& q, double s, const std::vector<double>& samples_per_m) const {
  ClearRegions& c = *cleared_;
  const size_t dofs = lever_dofs_.size(), links = levers_.size();
  const size_t n = c.count;
  if (n == 0 || dofs > kMaxLeverDofs) return -1;
  // q's lever dofs, in the centres' order.
  std::array<double, kMaxLeverDofs> q_lever;
  for (size_t d = 0; d < dofs; ++d) q_lever[d] = q[lever_dofs_[d]];
  // The further samples of this move that stay in region r (-1: q is not in it).
  const auto inside = [&](size_t r) {
    const double* centre = &c.centres[r * dofs];
    const double* slack = &c.slack_m[r * links];
    std::array<double, kMaxLeverDofs> away;
    for (size_t d = 0; d < dofs; ++d) away[d] = std::abs(q_lever[d] - centre[d]);
    double further = INFINITY;
    // The tip first: it is nearest the obstacles, so a region it leaves is
    // rejected after one link.
    for (size_t i = links; i-- > 0;) {
      double moved = 0.0;
      for (const Lever& lever : levers_[i]) moved += away[static_cast<size_t>(lever.column)] * lever.reach_m;
      const double left = slack[i] - (moved * (1.0 + 1e-9) + 1e-15);
      if (left <= 0.0) return -1;
      // Each sample moves link i at most 1 / samples_per_m[i] (the same
      // weighted distance), so this many more stay inside (the product's
      // rounding lies far inside the inflation of that move).
      further = std::min(further, left * samples_per_m[i]);
    }
    return static_cast<int>(std::min(further, 1e9));
  };
  // The hint, then the regions after it (made along the same moves), then
  // the latest ones.
  for (size_t k = 0; k < kRegionsTried && k < n; ++k) {
    const size_t r = (c.hint + k) % n;
    if (const int further = inside(r); further >= 0) {
      c.hint = r;
      return further;
    }
  }
  for (size_t k = 0; k < kRegionsTried && k < n; ++k) {
    const size_t r = n - 1 - k;
    if (const int further = inside(r); further >= 0) {
      c.hint = r;
      return further;
    }
  }
  // Then those that cleared the previous move near the same fraction.
  const std::vector<ClearRegions::Used>& used = c.previous;
  const size_t mid = static_cast<size_t>(std::lower_bound(used.begin(), used.end(), ClearRegions::Used{s, 0}) - used.begin());
  for (size_t k = 0; k < 2 * kNeighboursTried; ++k) {
    // mid, mid - 1, mid + 1, mid - 2, ...
    const size_t step = (k + 1) / 2;
    if (k % 2 == 1 ? step > mid : mid + step >= used.size()) continue;
    const size_t r = used[k % 2 == 1 ? mid - step : mid + step].region;
    if (const int further = inside(r); further >= 0) {
      c.hint = r;
      return further;
    }
  }
  return -1;
}

bool JointMoveChecker::HeldInPart(const Eigen::VectorXd& q, std::vector<double>* left_m,
                                  std::vector<char>* query) const {
  ClearRegions& c = *cleared_;
  const size_t dofs = lever_dofs_.size(), links = levers_.size();
  const size_t n = c.count;
  if (n == 0 || dofs > kMaxLeverDofs) return false;
  std::array<double, kMaxLeverDofs> q_lever;
  for (size_t d = 0; d < dofs; ++d) q_lever[d] = q[lever_dofs_[d]];
  // How many links region r does not hold at q, with the slack the others
  // have left (as Cleared works it out).
  const auto held = [&](size_t r, std::vector<double>* left, std::vector<char>* not_held) {
    const double* centre = &c.centres[r * dofs];
    const double* slack = &c.slack_m[r * links];
    std::array<double, kMaxLeverDofs> away;
    for (size_t d = 0; d < dofs; ++d) away[d] = std::abs(q_lever[d] - centre[d]);
    left->resize(links);
    not_held->resize(links);
    size_t missing = 0;
    for (size_t i = 0; i < links; ++i) {
      double moved = 0.0;
      for (const Lever& lever : levers_[i]) moved += away[static_cast<size_t>(lever.column)] * lever.reach_m;
      (*left)[i] = slack[i] - (moved * (1.0 + 1e-9) + 1e-15);
      // A link that has used up half its slack is queried again: the
      // slack it keeps would shrink with every sample held in part.
      (*not_held)[i] = !((*left)[i] > kKeptSlack * slack[i]);
      missing += (*not_held)[i] ? 1 : 0;
    }
    return missing;
  };
  // The latest region (most often this move's last query), then the hint.
  size_t best = held(n - 1, left_m, query);
  if (c.hint != n - 1) {
    const size_t other = held(c.hint, &c.candidate_left_m, &c.candidate_query);
    if (other < best) {
      best = other;
      std::swap(*left_m, c.candidate_left_m);
      std::swap(*query, c.candidate_query);
    }
  }
  return best < links;
}

void JointMoveChecker::AddCleared(const Eigen::VectorXd& q, const std::vector<double>& slack_m) const {
  if (lever_dofs_.size() > kMaxLeverDofs) return;
  for (double s : slack_m) {
    if (!(s > 0.0)) return;  // a region of nothing
  }
  ClearRegions& c = *cleared_;
  for (int dof : lever_dofs_) c.centres.push_back(q[dof]);
  c.slack_m.insert(c.slack_m.end(), slack_m.begin(), slack_m.end());
  ++c.count;
}

bool JointMoveChecker::operator()(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const {
  ClearRegions& c = *cleared_;
  double largest = 0.0;
  for (Eigen::Index i = 0; i < from.size(); ++i) largest = std::max(largest, std::abs(to[i] - from[i]));
  const int intervals = std::max(1, static_cast<int>(std::ceil(largest / resolution_rad_ - 1e-9)));
  // How far a point of each moving link can move between samples, inflated
  // a little against rounding.
  std::vector<double>& per_sample_m = c.per_sample_m;
  per_sample_m.assign(levers_.size(), 0.0);
  for (size_t i = 0; i < levers_.size(); ++i) {
    for (const Lever& lever : levers_[i]) per_sample_m[i] += std::abs(to[lever.dof] - from[lever.dof]) * lever.reach_m;
    per_sample_m[i] = per_sample_m[i] / intervals * (1.0 + 1e-9) + 1e-15;
  }
  c.samples_per_m.resize(per_sample_m.size());
  for (size_t i = 0; i < per_sample_m.size(); ++i) c.samples_per_m[i] = 1.0 / per_sample_m[i];
  robots::Kinematics& kin = c.kin;
  if (kin.X_WL.empty()) {
    kin.X_WL.resize(moving_->links().size());
    kin.axis_W.resize(static_cast<size_t>(moving_->num_dofs()));
    kin.p_WJ.resize(static_cast<size_t>(moving_->num_dofs()));
    kin.X_WL[0] = X_WB_;
  }
  Eigen::VectorXd& q = c.q;
  q.resize(from.size());
  std::vector<double>& slack_m = c.query_slack_m;
  size_t start_hint = c.hint;  // where this move's first sample was cleared
  c.current.clear();
  const auto done = [&c] { std::swap(c.previous, c.current); };
  for (int k = 0; k <= intervals;) {
    const double s = static_cast<double>(k) / intervals;
    // The regions only look at the lever dofs; the rest waits for a query.
    for (int d : lever_dofs_) q[d] = from[d] + s * (to[d] - from[d]);
    if (const int further = Cleared(q, s, c.samples_per_m); further >= 0) {
      if (k == 0) start_hint = c.hint;
      c.current.push_back({s, c.hint});
      const int skip = std::min(further, intervals - k);
      *queries_ += 1 + skip;
      k += 1 + skip;
      continue;
    }
    ++*queries_;
    // The links a region still holds need no query.
    const bool in_part = HeldInPart(q, &c.left_m, &c.query);
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = from[i] + s * (to[i] - from[i]);
    robots::ForwardKinematicsOfLinks(*moving_, q, posed_links_, &kin);
    scene_->SetMoving(kin);
    const int touched = in_part ? scene_->FirstTouchedExcept(allowed_, clearance_m_, &slack_m, c.query)
                                : scene_->FirstTouchedExcept(allowed_, clearance_m_, &slack_m);
    if (touched >= 0) {
      c.hint = start_hint;
      done();
      return false;
    }
    if (in_part) {
      for (size_t i = 0; i < slack_m.size(); ++i) {
        if (!c.query[i]) slack_m[i] = c.left_m[i];
      }
    }
    const size_t before = c.count;
    AddCleared(q, slack_m);
    if (c.count > before) c.current.push_back({s, before});
    if (k == 0 && c.count > 0) start_hint = c.count - 1;
    int skip = intervals - k;
    for (size_t i = 0; i < slack_m.size(); ++i) {
      const double samples = slack_m[i] / per_sample_m[i];
      if (samples < skip) skip = static_cast<int>(samples);
    }
    *queries_ += skip;
    k += 1 + skip;
  }
  // The next move likely starts where this one did (the same reference).
  c.hint = start_hint;
  done();
  return true;
}

}  // namespace naobox::planner
