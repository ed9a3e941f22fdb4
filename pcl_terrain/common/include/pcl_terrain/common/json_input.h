#pragma once
/// \file json_input.h
/// \brief Reading JSON the one safe way: every JSON and JSON Lines input of the toolkit (rule and
/// detector files, side files, manifests, dataset specs, classify records, models) goes through
/// here.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace pcl_terrain::io {

/// \brief Deepest nesting accepted (objects and arrays); real files of the toolkit need 6.
constexpr int kMaxJsonDepth = 64;

/// \brief Why a text is not acceptable JSON; what() says where ("line L, column C: ...").
class JsonInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief Parses text as one JSON value, refusing what nlohmann accepts silently or cannot survive:
/// nesting deeper than kMaxJsonDepth (a few thousand levels overflow the stack of recursive code
/// that walks or frees the value), a key repeated in one object (the later would silently win), and
/// syntax errors, each with the line and column. \throws JsonInputError
nlohmann::json parseJson(const std::string& text);

}  // namespace pcl_terrain::io
