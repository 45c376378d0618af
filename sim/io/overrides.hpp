// Overriding values of a content table by dotted key ("sphere.mass_kg" = 10): every key must
// already exist in the base table, and the new value must have the same kind (number, bool,
// string). Used for a scenario's [params] over a vehicle file and [environment] over
// content/environment.toml.
#pragma once

#include <toml++/toml.h>

#include <string>

namespace singletrack::io {

// `overrides` may hold quoted dotted keys ("a.b" = 1) or nested tables (a.b = 1); both mean
// the path a -> b in `base`. Errors: InputError(file, prefix + "." + key, reason).
void apply_dotted_overrides(toml::table& base, const toml::table& overrides,
                            const std::string& file, const std::string& prefix);

}  // namespace singletrack::io
