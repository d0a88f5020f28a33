#pragma once
// Elements as JSON, for operators (aquapool-ctl) and cluster configs. Field names are
// those of elements.hpp. Parsing names the field that is missing or of the wrong type.

#include <nlohmann/json.hpp>

#include "pools/elements.hpp"

namespace aquapool::pools {

nlohmann::json element_to_json(PoolKind kind, std::span<const std::byte> bytes);

// Fields present in `json` replace those of `base`; absent ones keep base's value.
// A data element is a JSON array of floats. Throws ProtocolError(InvalidArgument).
Bytes element_from_json(PoolKind kind, const nlohmann::json& json, std::span<const std::byte> base);

}  // namespace aquapool::pools
