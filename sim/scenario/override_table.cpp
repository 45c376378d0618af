// OverrideTable: a toml::table behind an opaque handle (the public headers name no TOML type).
#include <sstream>

#include "singletrack/content_tables.hpp"

namespace singletrack {

OverrideTable::OverrideTable() : contents_(std::make_unique<Contents>()) {}
OverrideTable::~OverrideTable() = default;
OverrideTable::OverrideTable(const OverrideTable& other)
    : contents_(std::make_unique<Contents>(*other.contents_)) {}
OverrideTable& OverrideTable::operator=(const OverrideTable& other) {
  if (this != &other) *contents_ = *other.contents_;
  return *this;
}
// A moved-from table is left empty, not without contents: every table has its Contents.
OverrideTable::OverrideTable(OverrideTable&& other) noexcept
    : contents_(std::make_unique<Contents>()) {
  contents_.swap(other.contents_);
}
OverrideTable& OverrideTable::operator=(OverrideTable&& other) noexcept {
  contents_.swap(other.contents_);
  return *this;
}

bool OverrideTable::empty() const {
  return contents_->table.empty();
}

bool OverrideTable::sets(const std::string& dotted_key) const {
  return contents_->table.contains(dotted_key) ||
         static_cast<bool>(contents_->table.at_path(dotted_key));
}

std::string OverrideTable::to_toml() const {
  std::ostringstream out;
  out << contents_->table;
  return out.str();
}

}  // namespace singletrack
