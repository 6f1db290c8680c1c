#pragma once
// The [model] and [wall] tables of a config file → contact::ModelParams / WallModel, with the
// paper's values as defaults (docs/contact-model.md, "Parameters") and the allowed ranges enforced.

#include "contact/model.hpp"
#include "io/toml_section.hpp"

namespace granlab::io {

contact::ModelParams read_model(TomlSection& t, const contact::ModelParams& defaults = {});
contact::WallModel read_wall_model(TomlSection& t, const contact::WallModel& defaults = {});

}  // namespace granlab::io
