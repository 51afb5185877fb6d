#include "mapfkc/format/input_error.hpp"

#include <utility>

namespace mapfkc {
namespace {

std::string compose(const std::string& file, const std::string& where, const std::string& message) {
  std::string text = file.empty() ? std::string("<input>") : file;
  if (!where.empty()) text += ": " + where;
  return text + ": " + message;
}

}  // namespace

InputError::InputError(std::string file, std::string where, std::string message)
    : std::runtime_error(compose(file, where, message)),
      file_(std::move(file)),
      where_(std::move(where)),
      message_(std::move(message)) {}

}  // namespace mapfkc
