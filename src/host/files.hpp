// Whole files for the host side: each call returns false with a message
// naming the file ("PATH: cannot open", "PATH: cannot write").
#ifndef TURF_HOST_FILES_HPP
#define TURF_HOST_FILES_HPP

#include <cstddef>
#include <string>

namespace turf {
namespace host {

bool read_file(const std::string& path, std::string* bytes, std::string* error);
bool write_file(const std::string& path, const void* bytes, std::size_t size, std::string* error);
bool write_file(const std::string& path, const std::string& bytes, std::string* error);
// The directory, made when missing (its parent must exist); "" is the current one.
bool make_dir(const std::string& path, std::string* error);

}  // namespace host
}  // namespace turf

#endif  // TURF_HOST_FILES_HPP
