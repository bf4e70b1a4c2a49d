#include "learning/agents/module_model.h"

#include <span>

#include "core/named_values.h"

namespace tooluse::learning {

namespace {

constexpr core::NamedValue<ModelKind> kNames[] = {
    {"nn", ModelKind::nn},
    {"lwlr", ModelKind::lwlr},
};

}  // namespace

ModelKind parse_model_kind(std::string_view name) {
  return core::parse_named(std::span<const core::NamedValue<ModelKind>>(kNames), name,
                           "sensorimotor model");
}

std::string_view to_string(ModelKind kind) {
  return core::name_of(std::span<const core::NamedValue<ModelKind>>(kNames), kind);
}

}  // namespace tooluse::learning
