// Binary files (figures) embedded in an HTML page as base64 data: URIs, so the page needs
// no other file and no network (run/report_html.hpp). Strings: io/markup_text.hpp.
#pragma once

#include <string>
#include <string_view>

namespace granpipe {

/// `bytes` in base64 (RFC 4648, with padding, no line breaks).
std::string base64_encode(std::string_view bytes);

/// "data:MIME;base64,..." of `bytes`.
std::string data_uri(std::string_view mime, std::string_view bytes);

}  // namespace granpipe
