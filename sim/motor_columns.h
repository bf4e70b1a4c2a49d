#pragma once
// The names of the motor vector's columns, as tooluse writes them: m0, m1,
// ... (docs/run-outputs.md), in the order of the vector (the DMP weights of
// each joint and of the gripper, then, where the profile has them, the DMP
// goals). `samples.columns.txt` names samples.npy's motor columns so, and
// `tooluse execute` accepts them, joined by commas, as the header line of a
// motor CSV (apps/motor_csv.h).
#include <string>
#include <vector>

namespace tooluse::sim {

std::vector<std::string> motor_column_names(int motor_dims);

// The names joined by commas: the header line of a motor CSV.
std::string motor_header(int motor_dims);

}  // namespace tooluse::sim
