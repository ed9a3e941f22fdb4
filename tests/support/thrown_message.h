#pragma once
// What an error says: the tests assert on the message (file name and reason), not on "it threw".
#include <string>

namespace pcl_terrain::test {

/// \brief what() of the E that f() throws, or "no error" when it returns.
template <typename E, typename F>
std::string thrownMessage(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace pcl_terrain::test
