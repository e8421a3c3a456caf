// Destroying an nlohmann DOM without allocating (internal to the importers). nlohmann's destructor
// moves every child of an array or object into a heap-allocated stack first, so destroying a DOM
// when memory has run out throws std::bad_alloc from a noexcept destructor: std::terminate. Torn
// down from the leaves, every container is empty when it is destroyed, and destroying an empty
// one allocates nothing. The recursion is bounded by the SAX pre-pass's depth limit.
#pragma once

namespace pathrail::importers {

template <typename Json>
void dismantle_json(Json& j) noexcept {
  if (j.is_array()) {
    for (Json& child : j) dismantle_json(child);
  } else if (j.is_object()) {
    for (auto& item : j.items()) dismantle_json(item.value());
  } else {
    return;
  }
  j.clear();  // the children are empty containers or scalars now
}

/// Holds a DOM and dismantles it (dismantle_json) when it goes out of scope.
template <typename Json>
struct DismantleOnExit {
  Json& json;
  ~DismantleOnExit() { dismantle_json(json); }
};

}  // namespace pathrail::importers
