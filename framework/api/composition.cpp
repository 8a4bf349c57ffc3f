#include "framework/api/composition.hpp"

#include <fmt/format.h>

#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

template <class Base>
void put(std::unique_ptr<Base>& slot, std::unique_ptr<Base> p) {
  slot = std::move(p);
}
template <class Base>
void put(std::vector<std::unique_ptr<Base>>& slot, std::unique_ptr<Base> p) {
  slot.push_back(std::move(p));
}
template <class Base>
std::size_t count(const std::unique_ptr<Base>& slot) {
  return slot ? 1 : 0;
}
template <class Base>
std::size_t count(const std::vector<std::unique_ptr<Base>>& slot) {
  return slot.size();
}

}  // namespace

void Composition::add(const std::string& name, const Params& p) {
  const Registry& reg = Registry::global();
  const PluginInfo* info = reg.find(name);
  if (!info) throw Error(fmt::format("no plug-in named '{}' is registered", name));
  switch (info->kind) {
#define COAGULUM_KIND_ADD(Base, kind_, name_, noun_, section_, count_, slot_) \
  case PluginKind::kind_: put(slot_, reg.make<Base>(name, p, medium)); return;
    COAGULUM_PLUGIN_KINDS(COAGULUM_KIND_ADD)
#undef COAGULUM_KIND_ADD
  }
}

std::size_t Composition::size(PluginKind kind) const {
  switch (kind) {
#define COAGULUM_KIND_SIZE(Base, kind_, name_, noun_, section_, count_, slot_) \
  case PluginKind::kind_: return count(slot_);
    COAGULUM_PLUGIN_KINDS(COAGULUM_KIND_SIZE)
#undef COAGULUM_KIND_SIZE
  }
  return 0;
}

}  // namespace coagulum
