// An experiment's `methods:` list (experiment_config.cpp).
#pragma once

#include "spanbench/common/config_reader.hpp"
#include "spanbench/loop/experiment.hpp"

namespace spanbench::loop {

/// Reads `methods:` into c->methods and c->variants: each entry a built-in method's name, or
/// a variant {name, method, set} whose config is <localizer_configs>/<method>.yaml with `set`
/// merged over it, validated as the method's own file is (file:line: key on bad input).
void ReadMethods(config::Reader& r, ExperimentConfig* c);

}  // namespace spanbench::loop
