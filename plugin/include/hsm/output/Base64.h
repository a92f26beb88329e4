#pragma once
/// @file Base64: RFC 4648 encoding (standard alphabet, '=' padding), for binary arrays inside
/// JSON (the report's typed arrays).

#include <cstddef>
#include <string>

namespace hsm {

std::string base64Encode(const void* data, std::size_t size);

}  // namespace hsm
