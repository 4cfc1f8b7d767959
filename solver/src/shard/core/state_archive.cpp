#include "shard/core/state_archive.hpp"

namespace shard {

void StateArchive::put_text(const std::string& name, const std::string& text) {
  put(name, std::span<const char>(text.data(), text.size()));
}

std::string StateArchive::get_text(const std::string& name) const {
  std::vector<char> chars;
  get(name, chars);
  return std::string(chars.begin(), chars.end());
}

void StateArchive::merge(const std::string& prefix, const StateArchive& part) {
  for (const auto& [name, entry] : part.entries_)
    entries_[prefix + "/" + name] = entry;
}

StateArchive StateArchive::section(const std::string& prefix) const {
  StateArchive part;
  const std::string head = prefix + "/";
  for (auto it = entries_.lower_bound(head); it != entries_.end(); ++it) {
    if (it->first.compare(0, head.size(), head) != 0) break;
    part.entries_[it->first.substr(head.size())] = it->second;
  }
  return part;
}

std::size_t StateArchive::size_bytes() const {
  std::size_t total = 0;
  for (const auto& [name, entry] : entries_)
    total += entry.bytes.size();
  return total;
}

bool operator==(const StateArchive& a, const StateArchive& b) {
  if (a.entries_.size() != b.entries_.size()) return false;
  auto i = a.entries_.begin();
  for (auto j = b.entries_.begin(); j != b.entries_.end(); ++i, ++j)
    if (i->first != j->first || i->second.scalar != j->second.scalar ||
        i->second.components != j->second.components || i->second.count != j->second.count ||
        i->second.bytes != j->second.bytes)
      return false;
  return true;
}

}  // namespace shard
