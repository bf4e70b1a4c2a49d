#pragma once
// Competence and progress, the quantities the interest models are made of
// (docs/model.md §4.3).
#include <span>

namespace tooluse::learning {

// -max(floor, |g - r|) / D: the competence of the `deviation` measure (the
// profile's competence_floor: 0.1 as first specified, 0 in the explauto
// the authors ran, divavrep cbf20ad).
double floored_competence(std::span<const double> goal, std::span<const double> reached,
                          double diagonal, double floor);
// -|g - r| / D: the competence of the `progress` measure (no floor).
double plain_competence(std::span<const double> goal, std::span<const double> reached,
                        double diagonal);
// exp(-10 |g - r|): SAGG-RIAC's competence, in double precision.
double sagg_competence(std::span<const double> goal, std::span<const double> reached);

// |mean(later) - mean(earlier)| of values in time order, the earlier half
// holding floor(n/2) of them; 0 for fewer than 2 values.
double half_progress(std::span<const double> values);

}  // namespace tooluse::learning
