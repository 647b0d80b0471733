#pragma once

#include <filesystem>

namespace wmr {

// Where wmr's own files are, found from the running program, never from a path baked in at
// build time: the program sits in `<root>/bin/` when installed (`<root>/src/` or
// `<root>/tests/` in a build tree), its models and scenarios in `<root>/share/wmr/`, and its
// optional parts (the frames plugin) in `<root>/lib/wmr/`. The build tree is laid out alike.

/// The folder above the running program's own folder; empty if it cannot be found. A
/// library loaded into another program (the Python module) sets it with set_install_root.
std::filesystem::path install_root();

/// Makes install_root() return `root` from now on, for code that runs inside a program that
/// is not wmr's (the interpreter). Call it once, before any other thread asks for the root.
void set_install_root(const std::filesystem::path& root);

/// `<root>/share/wmr`: the models and scenarios that ship with wmr.
std::filesystem::path data_dir();

/// `<root>/lib/wmr`: the parts loaded only when needed.
std::filesystem::path plugin_dir();

}  // namespace wmr
