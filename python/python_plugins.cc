#include "python/python_plugins.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "core/error.h"
#include "core/number_text.h"

namespace tooluse::python {

namespace py = pybind11;

namespace {

py::array_t<double> array_of(std::span<const double> v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

std::string description_of(const py::object& obj) {
  const py::handle type = py::type::handle_of(obj);
  return py::str(type.attr("__module__")).cast<std::string>() + "." +
         py::str(type.attr("__qualname__")).cast<std::string>();
}

void require_methods(const py::object& obj, const std::string& what,
                     std::initializer_list<const char*> methods) {
  for (const char* m : methods) {
    if (!py::hasattr(obj, m) || !PyCallable_Check(obj.attr(m).ptr())) {
      throw core::InputError(what + ": " + description_of(obj) + " has no method " + m +
                             "() (a plug-in model needs infer(goal) and update(x, y); an "
                             "interest, interest() and update(goal, reached))");
    }
  }
}

// The Python object a plug-in wraps, and the key it was given under (for
// messages). Released with the GIL: the last reference may go from a
// thread that does not hold it (the trial's, after a run).
class Held {
 public:
  Held(py::object obj, std::string key) : obj_(std::move(obj)), key_(std::move(key)) {}
  ~Held() {
    py::gil_scoped_acquire gil;
    obj_ = py::object();
  }
  Held(const Held&) = delete;
  Held& operator=(const Held&) = delete;
  std::string described() const {
    py::gil_scoped_acquire gil;
    return description_of(obj_);
  }

 protected:
  py::object obj_;
  std::string key_;
};

class PyPluginModel final : public learning::PluginModel, Held {
 public:
  using Held::Held;
  void update(std::span<const double> x, std::span<const double> y) override {
    if (muted) return;
    py::gil_scoped_acquire gil;
    obj_.attr("update")(array_of(x), array_of(y));
  }
  void infer(std::span<const double> goal, std::vector<double>& x) override {
    py::gil_scoped_acquire gil;
    const py::object r = obj_.attr("infer")(array_of(goal));
    const std::string what = key_ + ".infer()";
    py::array a;
    try {
      a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
    } catch (const py::error_already_set&) {
    }
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.size()) != x.size()) {
      throw core::InputError(what + " returned " + py::repr(r).cast<std::string>().substr(0, 80) +
                             ": expected " + std::to_string(x.size()) +
                             " numbers (the module's input space)");
    }
    const double* p = static_cast<const double*>(a.data());
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (!std::isfinite(p[j])) {
        throw core::InputError(what + " returned value " + std::to_string(j + 1) + " '" +
                               core::format_number(p[j]) + "', which is not finite");
      }
      x[j] = p[j];
    }
  }
  std::string description() const override { return described(); }
  bool muted = false;
};

class PyPluginInterest final : public learning::PluginInterest, Held {
 public:
  using Held::Held;
  void update(std::span<const double> goal, std::span<const double> reached) override {
    if (muted) return;
    py::gil_scoped_acquire gil;
    obj_.attr("update")(array_of(goal), array_of(reached));
  }
  double interest() override {
    py::gil_scoped_acquire gil;
    const py::object r = obj_.attr("interest")();
    // A real number (int, float, NumPy's), not a bool or a text.
    const bool real = !py::isinstance<py::bool_>(r) && !py::isinstance<py::str>(r) &&
                      !py::isinstance<py::bytes>(r) && PyNumber_Check(r.ptr()) &&
                      !PyComplex_Check(r.ptr());
    double v = 0;
    try {
      if (!real) throw py::type_error("not a real number");
      v = py::float_(r).cast<double>();
    } catch (const py::error_already_set&) {
      throw core::InputError(key_ + ".interest() returned " + py::repr(r).cast<std::string>() +
                             ": expected a number >= 0");
    } catch (const py::type_error&) {
      throw core::InputError(key_ + ".interest() returned " + py::repr(r).cast<std::string>() +
                             ": expected a number >= 0");
    }
    if (!(v >= 0) || !std::isfinite(v)) {
      throw core::InputError(key_ + ".interest() returned " + core::format_number(v) +
                             ": expected a finite number >= 0 (the module choice draws in "
                             "proportion to the interests)");
    }
    return v;
  }
  std::string description() const override { return described(); }
  bool muted = false;
};

template <typename Wrapper, typename Map>
void fill(const py::object& given, const char* arg, std::initializer_list<const char*> methods,
          Map& out) {
  if (given.is_none()) return;
  if (!py::isinstance<py::dict>(given)) {
    throw core::InputError(std::string(arg) + ": expected a dict of module name -> object, got " +
                           py::str(py::type::handle_of(given).attr("__name__")).cast<std::string>());
  }
  for (const auto& [k, v] : given.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) {
      throw core::InputError(std::string(arg) + ": a key is " + py::cast<std::string>(py::repr(k)) +
                             ", not a module's name");
    }
    const std::string name = py::cast<std::string>(k);
    const std::string key = std::string(arg) + "['" + name + "']";
    const py::object obj = py::reinterpret_borrow<py::object>(v);
    require_methods(obj, key, methods);
    out[name] = std::make_shared<Wrapper>(obj, key);
  }
}

}  // namespace

learning::Plugins plugins_of(const py::object& models, const py::object& interests) {
  learning::Plugins p;
  fill<PyPluginModel>(models, "models", {"infer", "update"}, p.models);
  fill<PyPluginInterest>(interests, "interests", {"interest", "update"}, p.interests);
  return p;
}

void set_plugins_muted(const learning::Plugins& plugins, bool muted) {
  for (const auto& [name, m] : plugins.models) static_cast<PyPluginModel&>(*m).muted = muted;
  for (const auto& [name, i] : plugins.interests) static_cast<PyPluginInterest&>(*i).muted = muted;
}

}  // namespace tooluse::python
