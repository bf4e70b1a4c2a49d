#pragma once
// A double as the shortest text that reads back to the same double ("0.1",
// "1e-05", "3"): how every CSV file of a run writes its numbers.
#include <string>

namespace tooluse::core {

std::string format_number(double v);

}  // namespace tooluse::core
