// SPDX-License-Identifier: MIT
// A store path as an SQLite file: URI, for the runtime and the generator
// (shared/: the internal headers both build on; not installed).
#pragma once

#include <string>

namespace fpo::detail {

// "file:" + path, every byte outside the unreserved set and '/' percent-encoded,
// so a store argument is always a file path, never an SQLite URI: '?', '#' and
// '%' in a name cannot end the path early, and "file:x.sqlite" names a file of
// that name. An absolute path gets "file://" (an empty authority, even for
// "//x"). The caller appends its query ("?mode=ro", ...).
inline std::string file_uri(const std::string& path) {
  static const char hex[] = "0123456789ABCDEF";
  std::string uri = !path.empty() && path.front() == '/' ? "file://" : "file:";
  for (const unsigned char c : path) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '.' || c == '_' || c == '~' || c == '/';
    if (plain) {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += hex[c >> 4];
      uri += hex[c & 0xf];
    }
  }
  return uri;
}

}  // namespace fpo::detail
