#include "learning/models/lbfgsb_minimizer.h"

#include <cfloat>
#include <cstddef>
#include <cstring>

// L-BFGS-B 3.0 as Debian's liblbfgsb builds it: scipy's signature, with
// maxls last among the arguments, then the lengths of the two strings.
extern "C" void setulb_(int* n, int* m, double* x, double* l, double* u, int* nbd, double* f,
                        double* g, double* factr, double* pgtol, double* wa, int* iwa, char* task,
                        int* iprint, char* csave, int* lsave, int* isave, double* dsave, int* maxls,
                        std::size_t task_len, std::size_t csave_len);

namespace tooluse::learning {

namespace {

constexpr std::size_t kTaskLength = 60;

bool starts_with(const char* task, const char* prefix) {
  return std::strncmp(task, prefix, std::strlen(prefix)) == 0;
}

void set_task(char* task, const char* text) {
  std::memset(task, ' ', kTaskLength);
  std::memcpy(task, text, std::strlen(text));
}

}  // namespace

LbfgsbResult LbfgsbMinimizer::minimize(const Function& f, std::span<const sim::Interval> bounds,
                                       std::vector<double>& x) {
  int n = static_cast<int>(x.size());
  int m = options_.maxcor;
  lower_.resize(n);
  upper_.resize(n);
  nbd_.assign(n, 2);  // bounded on both sides
  for (int j = 0; j < n; ++j) {
    lower_[j] = bounds[j].min;
    upper_[j] = bounds[j].max;
  }
  gradient_.assign(n, 0.0);
  wa_.assign(static_cast<std::size_t>(2 * m * n + 5 * n + 11 * m * m + 8 * m), 0.0);
  iwa_.assign(static_cast<std::size_t>(3 * n), 0);
  lsave_.assign(4, 0);
  isave_.assign(44, 0);
  dsave_.assign(29, 0.0);
  char task[kTaskLength], csave[kTaskLength];
  set_task(task, "START");
  set_task(csave, "");
  double value = 0;
  double factr = options_.ftol / DBL_EPSILON;
  double pgtol = options_.gtol;
  int iprint = -1;
  int maxls = 20;
  LbfgsbResult result;
  while (true) {
    setulb_(&n, &m, x.data(), lower_.data(), upper_.data(), nbd_.data(), &value, gradient_.data(),
            &factr, &pgtol, wa_.data(), iwa_.data(), task, &iprint, csave, lsave_.data(),
            isave_.data(), dsave_.data(), &maxls, kTaskLength, kTaskLength);
    if (starts_with(task, "FG")) {
      if (result.evaluations > options_.maxfun) {
        set_task(task, "STOP: TOTAL NO. of f AND g EVALUATIONS EXCEEDS LIMIT");
        continue;
      }
      value = f(x);
      ++result.evaluations;
      probe_ = x;
      for (int k = 0; k < n; ++k) {
        // scipy adds the vector epsilon e_k: x_j + 0.0 elsewhere, exactly x_j.
        probe_[k] = x[k] + options_.epsilon;
        gradient_[k] = (f(probe_) - value) / options_.epsilon;
        ++result.evaluations;
        probe_[k] = x[k];
      }
    } else if (starts_with(task, "NEW_X")) {
      ++result.iterations;
    } else {
      break;
    }
  }
  std::size_t end = kTaskLength;
  while (end > 0 && task[end - 1] == ' ') --end;
  result.task.assign(task, end);
  return result;
}

}  // namespace tooluse::learning
