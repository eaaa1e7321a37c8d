/// \file case_keys.hpp
/// \brief The case-file key of an hf::InputError thrown below studies/.
///
/// The layers below studies/ key an input error by the field of the object they validate
/// ("chordwise_panels" of MeshOptions, "chord[5]" of PropellerParams, "youngs_modulus" of
/// IsotropicMaterial, "design.variables[2].lower" of PropellerProblemSetup) and never name a key of
/// the case file. studies/ knows where each object sits in the case file: where it hands one to a
/// lower layer it runs the call through WithCaseKeys, which puts the section back (and renames
/// the fields the case file spells differently), so that LocateInputError (load.hpp) finds the
/// key's file:line:column.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "parametrization/core/error.hpp"

namespace hf {

/// A field path of a lower-layer object (or the start of one) and the case-file key or section it
/// stands for.
struct CaseKey {
  std::string_view field;  ///< e.g. "fe_layers", "design.variables", "chord.abscissae"
  std::string_view key;    ///< e.g. "mesh.fe.layers", "optimize.variables", "flow.rpm"
  /// true: what follows the field is kept ("design.variables[2].lower" -> "optimize.variables[2].lower");
  /// false: the key replaces the whole path (the rest names nothing the case file has a key for).
  bool keep_rest = true;
};

/// Where the fields of a lower-layer object sit in the case file.
struct CaseKeys {
  std::string section;           ///< the section of the object's fields ("mesh"); "" = none
  std::vector<CaseKey> renamed;  ///< the fields whose key is not section + "." + field
};

/// The case-file key of lower-layer key `key`: the longest `renamed` field that is the key, or
/// starts it followed by '.' or '[', replaced by its case key; any other key within the section
/// (InputError::Within: "wake.revolutions" in "mesh" is "mesh.wake.revolutions", "" is "mesh").
std::string CaseKeyOf(const std::string& key, const CaseKeys& keys);

/// `e` with its key in case-file terms (CaseKeyOf); the message is kept.
InputError InCaseTerms(const InputError& e, const CaseKeys& keys);

/// Runs f() and returns its result; an hf::InputError it throws is rethrown in case-file terms.
/// Wrap only the call into the lower layer: a key studies/ made itself is a case key already.
template <class F>
decltype(auto) WithCaseKeys(const CaseKeys& keys, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const InputError& e) {
    throw InCaseTerms(e, keys);
  }
}

/// MeshOptions (MeshOptions::Validate, BuildPanelMesh, BuildSolidMesh): the section mesh.
const CaseKeys& MeshCaseKeys();
/// PropellerParams (Validate, PropellerSurface): geometry.propeller, its distributions (members
/// chord, pitch, ... and their abscissae) under geometry.propeller.distributions.
const CaseKeys& PropellerCaseKeys();
/// FoilParams (Validate, FoilSurface): geometry.foil.
const CaseKeys& FoilCaseKeys();

}  // namespace hf
