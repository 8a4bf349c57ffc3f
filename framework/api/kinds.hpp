#pragma once
// The plug-in kinds, listed once. Everything that depends on the kind of a
// plug-in is generated from this table: the PluginKind enumerators, KindOf
// (the kind of an API base class), kind_name, where a scenario names a
// plug-in of the kind, and the storage and dispatch of a Composition
// (framework/api/composition.hpp). A new kind is a new row here plus its API
// base class (and, for a kind the scenario names in a section of its own
// rather than under `interactions`, the parsing of that section); what the
// engine does with its plug-ins is then the only other code to write.
//
// X(Base, kind, name, noun, section, count, slot):
//   Base     the API base class a plug-in of the kind derives from
//   kind     its PluginKind enumerator
//   name     its name in messages and in `coagulum plugins`
//   noun     what one such plug-in is called in a sentence
//   section  where a scenario names it: "interactions" (a key of that
//            mapping), or the name of the section whose `kind` it is
//   count    one (a scene takes at most one) or many (in file order)
//   slot     the Composition member that holds the built plug-ins
#include <string_view>

#define COAGULUM_PLUGIN_KINDS(X)                                                                \
  X(NormalTerm, normal, "pair (non-contact normal)", "non-contact term", "interactions", many,  \
    normal_terms)                                                                               \
  X(ContactModel, contact, "pair (contact model)", "contact model", "interactions", one,        \
    contact_model)                                                                              \
  X(ContactTerm, contact_term, "pair (contact sub-model)", "contact sub-model", "interactions", \
    many, contact_terms)                                                                        \
  X(WallTerm, wall, "wall", "wall term", "interactions", many, wall_terms)                      \
  X(ParticleTerm, particle, "particle (fluid)", "particle term", "interactions", many,          \
    particle_terms)                                                                             \
  X(ThermalNoise, noise, "thermal noise", "thermal noise", "interactions", one, thermal_noise)  \
  X(Domain, domain, "domain", "domain", "domain", one, domain)                                  \
  X(Integrator, integrator, "integrator", "integrator", "integrator", one, integrator)

namespace coagulum {

#define COAGULUM_KIND_DECLARE(Base, kind_, name_, noun_, section_, count_, slot_) class Base;
COAGULUM_PLUGIN_KINDS(COAGULUM_KIND_DECLARE)
#undef COAGULUM_KIND_DECLARE

enum class PluginKind {
#define COAGULUM_KIND_ENUM(Base, kind_, name_, noun_, section_, count_, slot_) kind_,
  COAGULUM_PLUGIN_KINDS(COAGULUM_KIND_ENUM)
#undef COAGULUM_KIND_ENUM
};

// Every kind, in the table's order.
inline constexpr PluginKind kAllPluginKinds[] = {
#define COAGULUM_KIND_LIST(Base, kind_, name_, noun_, section_, count_, slot_) PluginKind::kind_,
    COAGULUM_PLUGIN_KINDS(COAGULUM_KIND_LIST)
#undef COAGULUM_KIND_LIST
};

// How many plug-ins of a kind a scene takes.
enum class KindCount { one, many };

// The kind of a plug-in API base class: KindOf<NormalTerm>::value is
// PluginKind::normal, KindOf<NormalTerm>::count KindCount::many.
template <class Base>
struct KindOf;
#define COAGULUM_KIND_OF(Base, kind_, name_, noun_, section_, count_, slot_) \
  template <>                                                                \
  struct KindOf<Base> {                                                      \
    static constexpr PluginKind value = PluginKind::kind_;                   \
    static constexpr KindCount count = KindCount::count_;                    \
  };
COAGULUM_PLUGIN_KINDS(COAGULUM_KIND_OF)
#undef COAGULUM_KIND_OF

// The properties of a kind, from the table.
struct KindInfo {
  PluginKind kind;
  const char* name;
  const char* noun;
  const char* section;
  KindCount count;
};

constexpr KindInfo kind_info(PluginKind k) {
  switch (k) {
#define COAGULUM_KIND_INFO(Base, kind_, name_, noun_, section_, count_, slot_) \
  case PluginKind::kind_: return {PluginKind::kind_, name_, noun_, section_, KindCount::count_};
    COAGULUM_PLUGIN_KINDS(COAGULUM_KIND_INFO)
#undef COAGULUM_KIND_INFO
  }
  return {k, "?", "?", "?", KindCount::many};
}

constexpr const char* kind_name(PluginKind k) { return kind_info(k).name; }

// Whether a scenario names plug-ins of this kind as keys of `interactions`
// (otherwise as the `kind` of the section kind_info(k).section).
constexpr bool is_interaction(PluginKind k) {
  return std::string_view(kind_info(k).section) == "interactions";
}

}  // namespace coagulum
