// polyview report: text made safe for HTML: escaped element text and attribute values, and file
// paths as URL paths (percent-encoded) for src attributes.
#pragma once

#include <string>
#include <string_view>

namespace pv {

// & < > " ' as character references: safe in element text and in quoted attribute values.
std::string html_escape(std::string_view text);

// A relative path with '/' separators as a URL path: every byte but A-Z a-z 0-9 - . _ ~ / is
// percent-encoded (UTF-8 bytes included), so "a b&c/x.png" -> "a%20b%26c/x.png".
std::string url_encode_path(std::string_view path);

}  // namespace pv
