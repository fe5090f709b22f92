#include "vbi/core/data_file.hpp"

#include <filesystem>

namespace vbi {

std::string data_file_problem(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || status.type() == std::filesystem::file_type::not_found) return "";
  if (status.type() != std::filesystem::file_type::regular)
    return "is not a regular file (a directory, device or FIFO)";
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    return "is larger than " + std::to_string(max_bytes >> 20) + " MiB: not a data file vbi reads";
  return "";
}

}  // namespace vbi
