#pragma once
// A researcher's own sensorimotor models and interest measures, standing
// for some modules' own in a trial the library runs (docs/python.md, "Your
// own model or interest"): given by module name. They are objects outside
// the library (the Python module's wrappers of Python objects), so the
// library knows them only by these interfaces and by a description that
// config.json records: a run with a plug-in is not the built-in
// condition's, and a resume must be given the same plug-ins.
//
// A module with a plug-in model keeps its nearest-neighbour store of the
// pairs it learns (what the agents and the dataset answer read: distances
// to its outputs, its nearest pair) and asks the plug-in for every inverse
// once it holds a pair (before, it draws a random input, as the built-in
// model does); a module above it reads no links into it (as above an LWLR
// module). A
// plug-in interest stands for the module's interest measure: the module
// still draws its goals uniformly in its output space, from the trial's
// random stream, and the module choice reads the plug-in's interest.
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace tooluse::learning {

class PluginModel {
 public:
  virtual ~PluginModel() = default;
  // Learn one pair (x in the module's input space, y in its output space).
  virtual void update(std::span<const double> x, std::span<const double> y) = 0;
  // An input for `goal`, into x: the caller has sized it to the input's
  // dimensions, which the answer must have.
  virtual void infer(std::span<const double> goal, std::vector<double>& x) = 0;
  virtual std::string description() const = 0;  // what config.json says it is
};

class PluginInterest {
 public:
  virtual ~PluginInterest() = default;
  // After an iteration in which the module chose `goal` and reached `reached`.
  virtual void update(std::span<const double> goal, std::span<const double> reached) = 0;
  virtual double interest() = 0;  // what the module choice reads, >= 0
  virtual std::string description() const = 0;
};

struct Plugins {
  std::map<std::string, std::shared_ptr<PluginModel>> models;        // by module name
  std::map<std::string, std::shared_ptr<PluginInterest>> interests;  // by module name
  bool empty() const { return models.empty() && interests.empty(); }
};

}  // namespace tooluse::learning
