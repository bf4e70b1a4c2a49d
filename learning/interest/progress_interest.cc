#include "learning/interest/progress_interest.h"

#include <algorithm>
#include <array>
#include <istream>
#include <ostream>

#include "core/error.h"
#include "core/named_values.h"
#include "learning/interest/competence.h"

namespace tooluse::learning {

namespace {
constexpr std::array<core::NamedValue<InterestMeasure>, 2> kMeasures = {{
    {"progress", InterestMeasure::progress},
    {"deviation", InterestMeasure::deviation},
}};
}  // namespace

InterestMeasure parse_interest_measure(std::string_view name) {
  return core::parse_named<InterestMeasure>(kMeasures, name, "interest measure");
}

std::string_view to_string(InterestMeasure m) {
  return core::name_of<InterestMeasure>(kMeasures, m);
}

ProgressInterest::ProgressInterest(SpaceDef space, InterestMeasure measure, int window,
                                   double floor, int deviation_k, int local_k)
    : space_(std::move(space)),
      measure_(measure),
      window_(window),
      floor_(floor),
      deviation_k_(deviation_k),
      local_k_(local_k),
      diagonal_(space_.diagonal()),
      goals_(space_.size, false) {}

void ProgressInterest::sample_goal(Random& random, std::vector<double>& goal) {
  random.uniform_in(space_.bounds, goal);
}

double ProgressInterest::competence(std::span<const double> goal,
                                    std::span<const double> reached) const {
  return measure_ == InterestMeasure::progress ? plain_competence(goal, reached, diagonal_)
                                               : floored_competence(goal, reached, diagonal_, floor_);
}

double ProgressInterest::mean_of_last(std::size_t n) const {
  n = std::min(n, competences_.size());
  if (n == 0) return 0;
  double s = 0;
  for (std::size_t i = competences_.size() - n; i < competences_.size(); ++i) s += competences_[i];
  return s / double(n);
}

double ProgressInterest::instantaneous(std::span<const double> goal,
                                       std::span<const double> reached_now) const {
  const double c = competence(goal, reached_now);
  if (measure_ == InterestMeasure::progress) {
    if (stored() == 0) return 0;
    // How much better (or worse) this movement did for g than the movement
    // made for the nearest earlier goal would have.
    const Neighbour n = goals_.nearest(goal);
    return std::abs(c - plain_competence(goal, reached(n.id), diagonal_));
  }
  double mu;
  if (stored() > static_cast<std::size_t>(deviation_k_)) {
    goals_.knn(goal, deviation_k_, scratch_);
    double s = 0;
    for (const Neighbour& n : scratch_) s += competences_[n.id];
    mu = s / double(scratch_.size());
  } else {
    mu = mean_of_last(static_cast<std::size_t>(window_));
  }
  return std::abs(c - mu);
}

void ProgressInterest::update(std::span<const double> goal, std::span<const double> reached_now,
                              Random& /*random*/) {
  const double i = instantaneous(goal, reached_now);
  interest_ += (i - interest_) / double(window_);
  append(goal, reached_now);
}

void ProgressInterest::append(std::span<const double> goal, std::span<const double> reached_now) {
  goals_.add(goal);
  competences_.push_back(competence(goal, reached_now));
  reached_.append(reached_now.data(), reached_now.size());
}

double ProgressInterest::local_interest(std::span<const double> point) const {
  values_.clear();
  if (stored() > static_cast<std::size_t>(local_k_)) {
    goals_.knn(point, local_k_, scratch_);
    std::sort(scratch_.begin(), scratch_.end(),
              [](const Neighbour& a, const Neighbour& b) { return a.id < b.id; });  // by time
    for (const Neighbour& n : scratch_) values_.push_back(competences_[n.id]);
  } else {
    const std::size_t n = std::min<std::size_t>(window_, stored());
    values_.assign(competences_.end() - static_cast<std::ptrdiff_t>(n), competences_.end());
  }
  return half_progress(values_);
}

void ProgressInterest::replay(std::span<const double> goal, std::span<const double> reached_now) {
  append(goal, reached_now);
}

void ProgressInterest::save(std::ostream& out) const {
  out.write(reinterpret_cast<const char*>(&interest_), sizeof interest_);
}

void ProgressInterest::load(std::istream& in) {
  in.read(reinterpret_cast<char*>(&interest_), sizeof interest_);
  if (!in) throw core::InputError("checkpoint: truncated interest state");
}

}  // namespace tooluse::learning
