// Bundled hands by name: <hands_dir>/<name>.urdf. The library knows no data path of its own; the
// caller (the Python package, a test) says where the URDFs are.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "matgrasp/robot/hand.hpp"

namespace matgrasp {

namespace fs = std::filesystem;

std::vector<std::string> bundled_hands(const std::string& hands_dir) {
  const fs::path dir(hands_dir);
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && it->path().extension() == ".urdf")
      names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::shared_ptr<const HandModel> load_hand(const std::string& name_or_path,
                                           const std::string& hands_dir) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       fs::path(name_or_path).extension() == ".urdf";
  if (is_path) return std::make_shared<const HandModel>(HandModel::from_urdf_file(name_or_path));
  const fs::path dir(hands_dir);
  const fs::path file = dir / (name_or_path + ".urdf");
  std::error_code ec;
  if (name_or_path.empty() || !fs::is_regular_file(file, ec)) {
    std::string known;
    for (const auto& n : bundled_hands(dir.string())) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("load_hand: '" + name_or_path + "' is neither a bundled hand (" +
                                (known.empty() ? "none found in " + dir.string() : known) +
                                ") nor a path to a .urdf file");
  }
  return std::make_shared<const HandModel>(HandModel::from_urdf_file(file.string()));
}

}  // namespace matgrasp
