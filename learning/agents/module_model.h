#pragma once
// Which sensorimotor model a module learns with: an architecture file's
// `model` key (docs/experiments.md), "nn" (the default: the study's
// nearest-neighbour model, docs/model.md §4.2) or "lwlr" (explauto's locally
// weighted linear regression, inverted by L-BFGS-B, as the authors' IROS
// 2016 study used it: docs/model.md §4.8), with its keys `k` and `sigma`.
#include <string_view>

#include "learning/models/lwlr_model.h"

namespace tooluse::learning {

enum class ModelKind { nn, lwlr };
ModelKind parse_model_kind(std::string_view name);  // InputError lists the known
std::string_view to_string(ModelKind kind);

struct ModuleModel {
  ModelKind kind = ModelKind::nn;
  int k = LwlrModel::kDefaultK;             // lwlr: the neighbours of a prediction
  double sigma = LwlrModel::kDefaultSigma;  // lwlr: the kernel's width, in input units
};

}  // namespace tooluse::learning
