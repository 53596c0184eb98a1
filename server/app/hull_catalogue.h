#pragma once
/// The boat types in the world and their hulls on the wire (State.hulls):
/// each type's hull is built and encoded once, when the first boat of that
/// type arrives; the revision changes whenever the set of types does, and
/// the loop sends the hulls after a change and then once a second, like the
/// course (docs/protocol.md "Boat hulls").

#include <map>
#include <string>

#include "boat/boat_config.h"
#include "coxswain.pb.h"

namespace cox::app {

class HullCatalogue {
 public:
  /// A boat of this config is in the world. Builds the hull if its type is
  /// new (the World built the same hull already, so this does not fail; if
  /// it does the type is left out and logged).
  void Add(const boat::BoatConfig& config);
  /// A scenario replaces every boat: forget the types (Add them again).
  void Clear();

  uint32_t revision() const { return revision_; }
  size_t size() const { return hulls_.size(); }
  /// Appends every type's hull to State.hulls.
  void ToWire(wire::State* out) const;
  /// The encoded size of every hull (for logs and docs).
  size_t WireBytes() const;

 private:
  std::map<std::string, wire::BoatHull> hulls_;  ///< by boat type
  uint32_t revision_{0};
};

}  // namespace cox::app
