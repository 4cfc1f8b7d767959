#include "shard/case/flaw_seeds.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <variant>

namespace shard {

namespace {
/// Calls visit(choice, row) for the seed row of each failure and damage model of the case.
template <class Spec, class Visit>
void for_each_seed(Spec& spec, Visit&& visit) {
  for (auto& material : spec.materials) {
    auto& model = material.model;
    if (model.failure)
      if (const auto row = model.failure->model->find("seed", model.failure->values))
        visit(material, *model.failure, *row);
    if (model.damage)
      if (const auto row = model.damage->model->find("seed", model.damage->values))
        visit(material, *model.damage, *row);
  }
}
}  // namespace

std::size_t count_flaw_seeds(const CaseSpec& spec) {
  std::size_t count = 0;
  for_each_seed(spec, [&](const auto&, const auto&, std::size_t) { ++count; });
  return count;
}

std::size_t offset_flaw_seeds(CaseSpec& spec, std::int64_t offset) {
  // Every seed is checked before any is moved, so a refused offset leaves the case as it was.
  for_each_seed(spec, [&](const MaterialSpec& material, const auto& choice, std::size_t row) {
    const std::int64_t seed = std::get<std::int64_t>(choice.values[row]);
    if ((offset > 0 && seed > std::numeric_limits<std::int64_t>::max() - offset) ||
        seed + offset < 0)
      throw std::invalid_argument("material '" + material.name + "': seed " + std::to_string(seed) +
                                  " moved by " + std::to_string(offset) +
                                  " is not a seed (an integer >= 0)");
  });
  std::size_t changed = 0;
  for_each_seed(spec, [&](const MaterialSpec&, auto& choice, std::size_t row) {
    choice.values[row] = std::get<std::int64_t>(choice.values[row]) + offset;
    ++changed;
  });
  return changed;
}

}  // namespace shard
