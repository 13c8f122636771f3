// The keyword-valued settings of a mission file: each enumeration with the one table that spells its
// enumerators. The loader parses with these tables, to_string prints with them, and the CLIs parse their
// options (hostsim --arith) and campaign files with them, so a keyword accepted in one place cannot be
// refused, or spelled differently, in another.
//
// Keywords<Enum>::kAll lists every enumerator once, in the order messages list the choices;
// Keywords<Enum>::kWhat is what a value is called in messages ("arithmetic").
#pragma once

#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace srpctl::mission {

enum class PlantModel {
  paper,              // the paper's A (+omega^2 on both position axes); reproduced, not physical (docs/design.md 6.1)
  gravity_gradient,   // two-body gravity linearized about the MECO position (the physical default)
  explicit_matrices,  // A, B, C, G given in the file
  // Clohessy-Wiltshire: the linearized relative motion about a circular orbit of radius |MECO position|, in
  // the Hill (LVLH) frame of the reference arc (states, measurements and commands; docs/design.md 7.1)
  clohessy_wiltshire
};
enum class ControllerDesign { lqr, place, hinf };
enum class ObserverDesign { place, kalman };
enum class SrpModel { constant, cannonball, flat_plate };
enum class ShadowModel { none, cylindrical, conical };  // conical: needs [forces] (the Sun's position)
// The truth model's forces of [forces] models (docs/force-models.md); spelled as srpctl::astro's ForceKind
// (hostsim converts them and its tests check that every name agrees).
enum class ForceName { j2, zonal, field, drag, sun, moon, srp };
enum class AtmosphereName { exponential, harris_priester };
// The reference arc the controller follows under [forces]: the Keplerian Lambert arc, or the arc corrected by
// differential correction to reach the target under the truth's forces.
enum class GuidanceReference { kepler, corrected };
enum class LambertBranch { low, high };
// Numbered as the firmware's fw::Arithmetic, the HIL link's Arith and the C entry point's lanes (checked
// by the mission tests), so that a lane index is the enumerator's value.
enum class Arithmetic { float64 = 0, float32 = 1, q31 = 2 };

template <typename Enum>
struct Keyword {
  std::string_view text;
  Enum value;
};

template <typename Enum>
struct Keywords;  // only the enumerations below have keywords

template <>
struct Keywords<PlantModel> {
  static constexpr std::string_view kWhat = "plant model";
  static constexpr Keyword<PlantModel> kAll[] = {{"paper", PlantModel::paper},
                                                 {"gravity-gradient", PlantModel::gravity_gradient},
                                                 {"explicit", PlantModel::explicit_matrices},
                                                 {"clohessy-wiltshire", PlantModel::clohessy_wiltshire}};
};
template <>
struct Keywords<ControllerDesign> {
  static constexpr std::string_view kWhat = "controller design";
  static constexpr Keyword<ControllerDesign> kAll[] = {
      {"lqr", ControllerDesign::lqr}, {"place", ControllerDesign::place}, {"hinf", ControllerDesign::hinf}};
};
template <>
struct Keywords<ObserverDesign> {
  static constexpr std::string_view kWhat = "observer design";
  static constexpr Keyword<ObserverDesign> kAll[] = {{"place", ObserverDesign::place},
                                                     {"kalman", ObserverDesign::kalman}};
};
template <>
struct Keywords<SrpModel> {
  static constexpr std::string_view kWhat = "SRP model";
  static constexpr Keyword<SrpModel> kAll[] = {
      {"constant", SrpModel::constant}, {"cannonball", SrpModel::cannonball}, {"flat-plate", SrpModel::flat_plate}};
};
template <>
struct Keywords<ShadowModel> {
  static constexpr std::string_view kWhat = "shadow model";
  static constexpr Keyword<ShadowModel> kAll[] = {
      {"none", ShadowModel::none}, {"cylindrical", ShadowModel::cylindrical}, {"conical", ShadowModel::conical}};
};
template <>
struct Keywords<ForceName> {
  static constexpr std::string_view kWhat = "force model";
  static constexpr Keyword<ForceName> kAll[] = {
      {"j2", ForceName::j2},   {"zonal", ForceName::zonal}, {"field", ForceName::field}, {"drag", ForceName::drag},
      {"sun", ForceName::sun}, {"moon", ForceName::moon},   {"srp", ForceName::srp}};
};
template <>
struct Keywords<AtmosphereName> {
  static constexpr std::string_view kWhat = "atmosphere model";
  static constexpr Keyword<AtmosphereName> kAll[] = {{"exponential", AtmosphereName::exponential},
                                                     {"harris-priester", AtmosphereName::harris_priester}};
};
template <>
struct Keywords<GuidanceReference> {
  static constexpr std::string_view kWhat = "guidance reference";
  static constexpr Keyword<GuidanceReference> kAll[] = {{"kepler", GuidanceReference::kepler},
                                                        {"corrected", GuidanceReference::corrected}};
};
template <>
struct Keywords<LambertBranch> {
  static constexpr std::string_view kWhat = "Lambert branch";
  static constexpr Keyword<LambertBranch> kAll[] = {{"low", LambertBranch::low}, {"high", LambertBranch::high}};
};
template <>
struct Keywords<Arithmetic> {
  static constexpr std::string_view kWhat = "arithmetic";
  static constexpr Keyword<Arithmetic> kAll[] = {
      {"double", Arithmetic::float64}, {"float", Arithmetic::float32}, {"q31", Arithmetic::q31}};
};

template <typename Enum, typename = void>
struct has_keywords : std::false_type {};
template <typename Enum>
struct has_keywords<Enum, std::void_t<decltype(Keywords<Enum>::kAll)>> : std::true_type {};

// The keyword of `value` ("gravity-gradient", "q31", ...); constexpr, so that other spellings (the
// firmware's, which cannot include this header) can be static_asserted against it.
template <typename Enum, typename = std::enable_if_t<has_keywords<Enum>::value>>
constexpr std::string_view to_string(Enum value) {
  for (const Keyword<Enum>& k : Keywords<Enum>::kAll) {
    if (k.value == value) return k.text;
  }
  return "?";  // not an enumerator: a cast gone wrong
}

// The enumerator spelled `text`, or nullopt.
template <typename Enum>
constexpr std::optional<Enum> from_string(std::string_view text) {
  for (const Keyword<Enum>& k : Keywords<Enum>::kAll) {
    if (k.text == text) return k.value;
  }
  return std::nullopt;
}

// Every keyword between `quote`s, separated by ", " but the last by `last_separator`:
// keyword_list<Arithmetic>("", " or ") is `double, float or q31`.
template <typename Enum>
std::string keyword_list(std::string_view quote, std::string_view last_separator = ", ") {
  std::string list;
  const std::size_t count = std::size(Keywords<Enum>::kAll);
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) list += i + 1 == count ? last_separator : std::string_view(", ");
    list.append(quote).append(Keywords<Enum>::kAll[i].text).append(quote);
  }
  return list;
}

// What to say of a keyword no enumerator has: `unknown arithmetic "x"; expected double, float or q31`.
template <typename Enum>
std::string unknown_keyword(std::string_view text) {
  return "unknown " + std::string(Keywords<Enum>::kWhat) + " \"" + std::string(text) + "\"; expected " +
         keyword_list<Enum>("", " or ");
}

// from_string, or std::invalid_argument "CONTEXT: " + unknown_keyword(text): never a silent default.
template <typename Enum>
Enum parse_keyword(std::string_view text, std::string_view context) {
  if (const std::optional<Enum> value = from_string<Enum>(text)) return *value;
  throw std::invalid_argument(std::string(context) + ": " + unknown_keyword<Enum>(text));
}

}  // namespace srpctl::mission
