// Tuned values back into a vehicle file, by text: a TOML library would drop the comments, and
// every value in a vehicle file carries its unit and source in one.
#include <fstream>
#include <sstream>

#include "singletrack/error.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/toml_reader.hpp"
#include "singletrack/vehicle.hpp"
#include "vehicle/vehicle_param_table.hpp"

namespace singletrack {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The table a header line opens ("[stabiliser.roll]  # ..." -> "stabiliser.roll"), or "".
std::string header(const std::string& line) {
  const std::string t = trim(line.substr(0, line.find('#')));
  if (t.size() < 2 || t.front() != '[' || t[1] == '[' || t.back() != ']') return "";
  return trim(t.substr(1, t.size() - 2));
}

}  // namespace

void write_vehicle_values(const std::filesystem::path& file,
                          const std::vector<std::pair<std::string, double>>& values) {
  const std::string name = file.string();
  std::vector<std::string> lines;
  {
    std::ifstream in(file);
    if (!in) throw InputError(name, "", "cannot read");
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  for (const auto& [key, value] : values) {
    // Only a parameter the table declares, within its range: the file must still read.
    const std::optional<ParamKey> param = find_param(key);
    if (!param || param->spec->kind == ParamKind::flag || param->spec->kind == ParamKind::list)
      throw InputError(name, key, "not a number parameter of a vehicle file");
    if (!param_in_range(*param->spec, value))
      throw InputError(name, key, io::toml_float(value) + " is outside its range");
    // "a.b.c[i]" -> table "a.b", leaf "c", index i.
    std::string path = key;
    int index = -1;
    if (const auto br = path.find('['); br != std::string::npos) {
      index = std::stoi(path.substr(br + 1));
      path = path.substr(0, br);
    }
    const auto dot = path.rfind('.');
    const std::string table = dot == std::string::npos ? "" : path.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? path : path.substr(dot + 1);
    std::string current;
    bool done = false;
    for (std::string& line : lines) {
      if (const std::string h = header(line); !h.empty()) {
        current = h;
        continue;
      }
      if (current != table) continue;
      const auto eq = line.find('=');
      if (eq == std::string::npos || trim(line.substr(0, eq)) != leaf) continue;
      const auto hash = line.find('#', eq);
      const std::string old_value =
          trim(line.substr(eq + 1, hash == std::string::npos ? std::string::npos : hash - eq - 1));
      std::string new_value = io::toml_float(value);
      if (index >= 0) {  // one element of [a, b, c]
        if (old_value.size() < 2 || old_value.front() != '[' || old_value.back() != ']')
          throw InputError(name, key, "not an array in the file");
        std::vector<std::string> items;
        std::stringstream ss(old_value.substr(1, old_value.size() - 2));
        for (std::string item; std::getline(ss, item, ',');) items.push_back(trim(item));
        if (index >= int(items.size()))
          throw InputError(name, key, "the array has no element " + std::to_string(index));
        items[std::size_t(index)] = new_value;
        new_value = "[";
        for (std::size_t i = 0; i < items.size(); ++i)
          new_value.append(i ? ", " : "").append(items[i]);
        new_value += "]";
      }
      // Keep the column where the comment starts, where the new value leaves room.
      std::string rebuilt = line.substr(0, eq + 1) + " " + new_value;
      if (hash != std::string::npos) {
        const std::size_t pad = rebuilt.size() + 1 < hash ? hash - rebuilt.size() : 1;
        rebuilt.append(pad, ' ').append(line.substr(hash));
      }
      line = rebuilt;
      done = true;
      break;
    }
    if (!done) throw InputError(name, key, "no such key in the file to write back to");
  }
  std::ostringstream text;
  for (const std::string& l : lines) text << l << '\n';
  io::parse_toml_text(text.str(), name);  // still valid TOML, or an error before anything is lost
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text.str();
    if (!out) throw InputError(name, "", "cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace singletrack
