#include "cli/run.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <ostream>
#include <vector>

#include "common/error.hpp"

namespace articula::cli {
namespace {

struct Commands {
  CLI::App* render = nullptr;
  CLI::App* pose = nullptr;
  CLI::App* curves = nullptr;
  CLI::App* compare = nullptr;
  CLI::App* preview = nullptr;
};

}  // namespace

int run(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  CLI::App app{"articula: renders key-framed articulated figures to PNG frames, off-screen", "articula"};
  app.set_version_flag("--version", std::string("articula ") + ARTICULA_VERSION);
  app.require_subcommand(1);
  Commands c;
  c.render = app.add_subcommand("render", "render a scene's animation to a PNG frame sequence");
  c.pose = app.add_subcommand("pose", "print link poses and the end effector's state vector as JSON");
  c.curves = app.add_subcommand("curves", "plot every animated channel against time into a PNG");
  c.compare = app.add_subcommand("compare", "compare two PNG images with thresholds (exit 1 if they differ)");
  c.preview = app.add_subcommand("preview", "render a contact sheet of mesh files");

  std::vector<std::string> argvTail(args.begin() + (args.empty() ? 0 : 1), args.end());
  std::reverse(argvTail.begin(), argvTail.end());  // CLI11 parses a reversed vector
  try {
    app.parse(argvTail);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kOk;
  } catch (const CLI::CallForVersion&) {
    out << app.version() << '\n';
    return kOk;
  } catch (const CLI::ParseError& e) {
    err << "articula: error: " << e.what() << '\n' << "usage: articula COMMAND [OPTIONS] (see articula --help)\n";
    return kBadInput;
  }
  try {
    err << "articula: error: command '" << app.get_subcommands().front()->get_name()
        << "' is not implemented yet\n";
    return kEnvironment;
  } catch (const InputError& e) {
    err << "articula: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const EnvironmentError& e) {
    err << "articula: error: " << e.what() << '\n';
    return kEnvironment;
  } catch (const std::exception& e) {
    err << "articula: internal error: " << e.what() << '\n';
    return kEnvironment;
  }
}

}  // namespace articula::cli
