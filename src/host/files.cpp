#include "host/files.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>

namespace turf {
namespace host {

bool read_file(const std::string& path, std::string* bytes, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = path + ": cannot open";
    return false;
  }
  char buf[65536];
  bytes->clear();
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes->append(buf, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) *error = path + ": cannot read";
  return !failed;
}

bool write_file(const std::string& path, const void* bytes, std::size_t size, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  const bool written = f != nullptr && std::fwrite(bytes, 1, size, f) == size;
  const bool closed = f != nullptr && std::fclose(f) == 0;
  if (written && closed) return true;
  *error = path + ": cannot write";
  return false;
}

bool write_file(const std::string& path, const std::string& bytes, std::string* error) {
  return write_file(path, bytes.data(), bytes.size(), error);
}

bool make_dir(const std::string& path, std::string* error) {
  if (path.empty() || mkdir(path.c_str(), 0777) == 0 || errno == EEXIST) return true;
  *error = "cannot create " + path;
  return false;
}

}  // namespace host
}  // namespace turf
