// A `deco` subcommand whose options are declared only when the command line names it. CLI11
// calls a subcommand's pre-parse callback as it meets the subcommand's name, before it reads any
// of the subcommand's arguments, checks them or prints the subcommand's --help; `deco --help`
// lists the subcommands by name and description alone. So a run builds the options (their
// validators, help texts and defaults) of its own subcommand, not of every one. The options of
// a subcommand not named do not exist: ask them only of the subcommand that ran.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <utility>

namespace deco {

inline CLI::App* addSubcommandOnUse(CLI::App& app, std::string name, std::string description,
                                    std::function<void(CLI::App&)> declareOptions) {
  CLI::App* command = app.add_subcommand(std::move(name), std::move(description));
  command->preparse_callback([command, declare = std::move(declareOptions)](std::size_t) { declare(*command); });
  return command;
}

}  // namespace deco
