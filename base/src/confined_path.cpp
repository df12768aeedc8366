#include "liondance/base/confined_path.h"

#include <cctype>
#include <system_error>

namespace liondance {

namespace fs = std::filesystem;

fs::path resolvedLocation(const fs::path& path) {
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (error) absolute = path;
  fs::path resolved = fs::weakly_canonical(absolute, error);
  if (error) return absolute.lexically_normal();
  return resolved.lexically_normal();
}

bool isInside(const fs::path& path, const fs::path& folder) {
  const fs::path p = resolvedLocation(path);
  const fs::path f = resolvedLocation(folder);
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi) {
    if (fi->empty() && std::next(fi) == f.end()) break;  // a trailing separator
    if (pi == p.end() || *pi != *fi) return false;
    ++pi;
  }
  return true;
}

int folderHolding(const fs::path& path, const std::vector<fs::path>& folders) {
  for (std::size_t i = 0; i < folders.size(); ++i)
    if (isInside(path, folders[i])) return static_cast<int>(i);
  return -1;
}

namespace {

std::string percentDecoded(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out.push_back(static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

/// "scheme:" at the start (RFC 3986: a letter, then letters, digits, + - .).
bool hasScheme(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (c == ':') return true;
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return false;
  }
  return false;
}

std::string why(const std::string& uri, const fs::path& folder) {
  if (uri.empty()) return "an empty URI names no file";
  if (uri.find('\0') != std::string::npos) return "a URI with a NUL byte";
  if (hasScheme(uri)) return "only data: URIs and relative paths are allowed, not another scheme";
  if (uri[0] == '/' || uri[0] == '\\')
    return "an absolute path; only paths relative to the asset's folder are allowed";
  if (uri[0] == '~' || uri[0] == '$')
    return "paths starting with ~ or $ are not expanded; name a file in the asset's folder";
  if (!isInside(folder / uri, folder))
    return "resolves to " + resolvedLocation(folder / uri).string() + ", outside the asset's folder " +
           resolvedLocation(folder).string();
  return "";
}

}  // namespace

std::string uriOutsideFolder(const std::string& uri, const fs::path& folder) {
  if (uri.rfind("data:", 0) == 0) return "";
  if (std::string raw = why(uri, folder); !raw.empty()) return raw;
  const std::string decoded = percentDecoded(uri);
  if (decoded != uri)
    if (std::string d = why(decoded, folder); !d.empty()) return d + " (once percent-decoded)";
  return "";
}

}  // namespace liondance
