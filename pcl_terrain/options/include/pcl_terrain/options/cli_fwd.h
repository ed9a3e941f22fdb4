#pragma once
/// \file cli_fwd.h
/// \brief CLI11's App, declared only: the option headers name it in signatures, and CLI/CLI.hpp
/// (about 6 s of compile time a file) is included by the files that add or parse options.

namespace CLI {
class App;
}  // namespace CLI
