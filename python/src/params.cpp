// SPDX-License-Identifier: MIT
// gouge._gouge.parse_params: a params.json read by gouge::io, exactly as `gouge slider --params` reads it.
#include <gouge/io/errors.hpp>
#include <gouge/io/params.hpp>

#include "bindings.hpp"

namespace gouge::python {

void bind_params(py::module_& m) {
  m.def(
      "parse_params",
      [](const std::string& text, const std::string& file, bool require_model) {
        try {
          return io::parse_params_law(text, file, require_model).source.dump();
        } catch (const io::InputError& e) {
          invalid(e.key(), e.value(), e.allowed(), "params");
        }
      },
      py::arg("text"), py::arg("file"), py::arg("require_model") = true,
      "The law record of a params.json's text (file names it in messages), as JSON text: gouge::io::parse_params_law's "
      "source. Raises InvalidParameter (field, value, allowed, scope 'params') for a malformed file.");
}

}  // namespace gouge::python
