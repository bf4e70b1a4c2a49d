// Where the profiles and the render style are looked up. In the build tree
// the compiled-in source path works as for the CLI; an installed package
// calls set_default_assets_dir with the copy installed beside it
// (<prefix>/share/tooluse/assets). $TOOLUSE_ASSETS still wins over both.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "python/bindings.h"
#include "sim/profile.h"

namespace tooluse::python {

void bind_assets(pybind11::module_& m) {
  m.def("assets_dir", &sim::assets_dir,
        "The assets folder in use: $TOOLUSE_ASSETS if set, else the default.");
  m.def("set_default_assets_dir", &sim::set_default_assets_dir, pybind11::arg("path"),
        "Replace the default assets folder ($TOOLUSE_ASSETS still wins).");
  m.def("known_profiles", &sim::known_profiles,
        "The profile names found in the assets folder, sorted.");
}

}  // namespace tooluse::python
