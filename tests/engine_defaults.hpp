// tests/engine_defaults.hpp: the engine's parameters at the config's defaults.
#pragma once
#include "config/config.hpp"

namespace gd::test {

// EngineParams at the defaults of src/config/keys.cpp (the one place they are written),
// for a test to change what it is about.
inline EngineParams default_engine() { return Config().engine_params(); }

}  // namespace gd::test
