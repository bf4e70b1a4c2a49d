// The learners' parts alone, from Python: the sensorimotor models (the
// study's nearest neighbour, explauto's LWLR) and the interest models
// (competence progress, random goals, SAGG-RIAC), each over a box of
// bounds and with a random generator of its own, seeded explicitly. They
// are the classes the agents are made of, so a part used alone answers as
// it does in a trial.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/number_text.h"
#include "learning/interest/progress_interest.h"
#include "learning/interest/random_interest.h"
#include "learning/interest/sagg_riac.h"
#include "learning/models/lwlr_model.h"
#include "learning/models/nearest_neighbour_model.h"
#include "learning/models/random.h"
#include "python/bindings.h"

namespace tooluse::python {

namespace py = pybind11;

namespace {

using Values = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A space of `bounds` (n x 2: min, max per dimension), checked.
learning::SpaceDef space_of(const Values& bounds, const std::string& what, bool motor = false) {
  if (bounds.ndim() != 2 || bounds.shape(1) != 2 || bounds.shape(0) < 1) {
    throw core::InputError(what + ": expected an n x 2 array of (min, max) per dimension");
  }
  learning::SpaceDef s;
  s.name = what;
  s.motor = motor;
  s.size = static_cast<int>(bounds.shape(0));
  const double* b = bounds.data();
  for (int j = 0; j < s.size; ++j) {
    const double lo = b[2 * j], hi = b[2 * j + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      throw core::InputError(what + "[" + std::to_string(j) + "]: expected finite min < max, got (" +
                             core::format_number(lo) + ", " + core::format_number(hi) + ")");
    }
    s.bounds.push_back({lo, hi});
  }
  return s;
}

std::span<const double> point(const Values& v, const char* what, int n) {
  if (v.ndim() != 1 || v.size() != n) {
    throw core::InputError(std::string(what) + ": expected " + std::to_string(n) +
                           " values, got " +
                           (v.ndim() == 1 ? std::to_string(v.size())
                                          : "an array of " + std::to_string(v.ndim()) +
                                                " dimensions"));
  }
  const std::span<const double> s(v.data(), static_cast<std::size_t>(n));
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (!std::isfinite(s[j])) {
      throw core::InputError(std::string(what) + ": value " + std::to_string(j + 1) + " '" +
                             core::format_number(s[j]) + "' is not finite");
    }
  }
  return s;
}

py::array_t<double> array_of(std::span<const double> v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

class PyNearestNeighbour {
 public:
  PyNearestNeighbour(const Values& input, const Values& output, bool noise, double noise_fraction,
                     const std::string& ties, std::uint64_t seed)
      : model_(space_of(input, "input_bounds", true), space_of(output, "output_bounds"), noise,
               learning::TieBreaker(learning::parse_neighbour_ties(ties), seed)),
        random_(seed) {
    if (!(noise_fraction >= 0) || !std::isfinite(noise_fraction)) {
      throw core::InputError("noise_fraction=" + core::format_number(noise_fraction) +
                             ": expected a number >= 0");
    }
    model_.set_noise_fraction(noise_fraction);
  }
  void update(const Values& x, const Values& y) {
    model_.update(point(x, "x", model_.input().size), point(y, "y", model_.output().size));
  }
  py::array_t<double> forward(const Values& x) const {
    require_pairs("forward");
    return array_of(model_.forward(point(x, "x", model_.input().size)));
  }
  py::array_t<double> inverse(const Values& goal) {
    model_.inverse(point(goal, "goal", model_.output().size), random_, x_);
    return array_of(x_);
  }
  py::object nearest_output_distance(const Values& p) const {
    const auto d = model_.nearest_output_distance(point(p, "point", model_.output().size));
    return d ? py::object(py::float_(*d)) : py::object(py::none());
  }
  std::size_t size() const { return model_.size(); }

 private:
  void require_pairs(const char* what) const {
    if (model_.size() == 0) {
      throw core::InputError(std::string(what) + "(): the model holds no pair yet (update() first)");
    }
  }
  learning::NearestNeighbourModel model_;
  learning::Random random_;
  std::vector<double> x_;
};

class PyLwlr {
 public:
  PyLwlr(const Values& input, const Values& output, bool noise, int k, double sigma,
         std::uint64_t seed)
      : model_(space_of(input, "input_bounds", true), space_of(output, "output_bounds"), noise,
               check_k(k), check_sigma(sigma)),
        random_(seed) {}
  void update(const Values& x, const Values& y) {
    model_.update(point(x, "x", model_.input().size), point(y, "y", model_.output().size));
  }
  py::array_t<double> forward(const Values& x) {
    if (model_.size() == 0) {
      throw core::InputError("forward(): the model holds no pair yet (update() first)");
    }
    model_.forward(point(x, "x", model_.input().size), y_);
    return array_of(y_);
  }
  py::array_t<double> inverse(const Values& goal) {
    model_.inverse(point(goal, "goal", model_.output().size), random_, x_);
    return array_of(x_);
  }
  std::size_t size() const { return model_.size(); }

 private:
  static int check_k(int k) {
    if (k < 1) throw core::InputError("k=" + std::to_string(k) + ": expected an integer >= 1");
    return k;
  }
  static double check_sigma(double s) {
    if (!(s > 0) || !std::isfinite(s)) {
      throw core::InputError("sigma=" + core::format_number(s) + ": expected a number > 0");
    }
    return s;
  }
  learning::LwlrModel model_;
  learning::Random random_;
  std::vector<double> x_, y_;
};

// Any interest model, with its space and generator.
class PyInterest {
 public:
  PyInterest(learning::SpaceDef space, std::unique_ptr<learning::InterestModel> model,
             std::uint64_t seed)
      : space_(std::move(space)), model_(std::move(model)), random_(seed) {}
  py::array_t<double> sample_goal() {
    model_->sample_goal(random_, goal_);
    return array_of(goal_);
  }
  void update(const Values& goal, const Values& reached) {
    model_->update(point(goal, "goal", space_.size), point(reached, "reached", space_.size),
                   random_);
  }
  double interest() const { return model_->interest(); }
  double local_interest(const Values& p) const {
    return model_->local_interest(point(p, "point", space_.size));
  }
  const learning::InterestModel& model() const { return *model_; }

 private:
  learning::SpaceDef space_;
  std::unique_ptr<learning::InterestModel> model_;
  learning::Random random_;
  std::vector<double> goal_;
};

int positive(int v, const char* what) {
  if (v < 1) throw core::InputError(std::string(what) + "=" + std::to_string(v) + ": expected an integer >= 1");
  return v;
}

}  // namespace

void bind_learners(py::module_& m) {
  py::class_<PyNearestNeighbour>(m, "NearestNeighbourModel")
      .def(py::init<const Values&, const Values&, bool, double, const std::string&, std::uint64_t>(),
           py::arg("input_bounds"), py::arg("output_bounds"), py::arg("noise"),
           py::arg("noise_fraction"), py::arg("ties"), py::arg("seed"))
      .def("update", &PyNearestNeighbour::update, py::arg("x"), py::arg("y"))
      .def("forward", &PyNearestNeighbour::forward, py::arg("x"))
      .def("inverse", &PyNearestNeighbour::inverse, py::arg("goal"))
      .def("nearest_output_distance", &PyNearestNeighbour::nearest_output_distance,
           py::arg("point"))
      .def("__len__", &PyNearestNeighbour::size);
  py::class_<PyLwlr>(m, "LwlrModel")
      .def(py::init<const Values&, const Values&, bool, int, double, std::uint64_t>(),
           py::arg("input_bounds"), py::arg("output_bounds"), py::arg("noise"), py::arg("k"),
           py::arg("sigma"), py::arg("seed"))
      .def("update", &PyLwlr::update, py::arg("x"), py::arg("y"))
      .def("forward", &PyLwlr::forward, py::arg("x"))
      .def("inverse", &PyLwlr::inverse, py::arg("goal"))
      .def("__len__", &PyLwlr::size);
  py::class_<PyInterest>(m, "InterestModel")
      .def("sample_goal", &PyInterest::sample_goal)
      .def("update", &PyInterest::update, py::arg("goal"), py::arg("reached"))
      .def_property_readonly("interest", &PyInterest::interest)
      .def("local_interest", &PyInterest::local_interest, py::arg("point"))
      .def_property_readonly("leaves", [](const PyInterest& i) -> py::object {
        const auto* s = dynamic_cast<const learning::SaggRiac*>(&i.model());
        if (!s) return py::none();
        py::list leaves;
        for (const auto& n : s->nodes()) {
          if (n.split_dim >= 0) continue;
          leaves.append(py::make_tuple(n.lo, n.hi, n.goals.size(), n.progress));
        }
        return leaves;
      });
  m.def(
      "progress_interest",
      [](const Values& bounds, const std::string& measure, int window, double floor,
         int deviation_neighbours, int local_neighbours, std::uint64_t seed) {
        learning::SpaceDef s = space_of(bounds, "bounds");
        auto model = std::make_unique<learning::ProgressInterest>(
            s, learning::parse_interest_measure(measure), positive(window, "window"), floor,
            positive(deviation_neighbours, "deviation_neighbours"),
            positive(local_neighbours, "local_neighbours"));
        return PyInterest(std::move(s), std::move(model), seed);
      },
      py::arg("bounds"), py::arg("measure"), py::arg("window"), py::arg("floor"),
      py::arg("deviation_neighbours"), py::arg("local_neighbours"), py::arg("seed"));
  m.def(
      "random_interest",
      [](const Values& bounds, std::uint64_t seed) {
        learning::SpaceDef s = space_of(bounds, "bounds");
        auto model = std::make_unique<learning::RandomInterest>(s);
        return PyInterest(std::move(s), std::move(model), seed);
      },
      py::arg("bounds"), py::arg("seed"));
  m.def(
      "sagg_riac",
      [](const Values& bounds, int split_size, int max_depth, int progress_window,
         int split_candidates, double temperature, std::uint64_t seed) {
        learning::SpaceDef s = space_of(bounds, "bounds");
        learning::SaggRiacParams p;
        p.max_goals_per_leaf = positive(split_size, "split_size");
        p.max_depth = positive(max_depth, "max_depth");
        p.progress_goals = positive(progress_window, "progress_window");
        p.random_split_values = positive(split_candidates, "split_candidates");
        if (!(temperature > 0) || !std::isfinite(temperature)) {
          throw core::InputError("temperature=" + core::format_number(temperature) +
                                 ": expected a number > 0");
        }
        p.temperature = temperature;
        auto model = std::make_unique<learning::SaggRiac>(s, p);
        return PyInterest(std::move(s), std::move(model), seed);
      },
      py::arg("bounds"), py::arg("split_size"), py::arg("max_depth"), py::arg("progress_window"),
      py::arg("split_candidates"), py::arg("temperature"), py::arg("seed"));
}

}  // namespace tooluse::python
