#include "scenarios/run_log.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "common/atomic_file.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;

std::vector<nlohmann::json> ReadRunLog(const std::string& path, const std::string& index_key, std::string* error) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  // The end of the last line kept: what follows it is cut away.
  std::string line;
  std::streamoff good_end = 0, pos = 0;
  while (std::getline(in, line)) {
    pos += static_cast<std::streamoff>(line.size()) + 1;
    if (in.eof()) break;  // no newline: cut short
    try {
      nlohmann::json j = nlohmann::json::parse(line);
      if (j.contains(index_key)) {
        out.push_back(std::move(j));
        good_end = pos;
      }
    } catch (const nlohmann::json::exception&) {
      break;
    }
  }
  in.close();
  std::error_code ec;
  if (fs::file_size(path, ec) != static_cast<uintmax_t>(good_end) && !ec) fs::resize_file(path, good_end, ec);
  if (ec && error) *error = "cannot repair " + path + ": " + ec.message();
  return out;
}

bool RunLog::Open(const std::string& path, std::string* error) {
  Close();
  path_ = path;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) *error = "cannot open " + path + ": " + std::strerror(errno);
  return fd_ >= 0;
}

bool RunLog::Append(const nlohmann::json& record, std::string* error) {
  if (fd_ < 0 || !WriteAllToFd(fd_, record.dump(-1, ' ', false, kReplaceInvalidUtf8) + "\n")) {
    *error = "cannot append to " + path_;
    return false;
  }
  ::fsync(fd_);
  return true;
}

void RunLog::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace spatula::scenarios
