// vbi: the command-line entry point. Parses the command line, dispatches to a command, and turns
// every failure into one line on stderr and a non-zero exit status:
//   2 = bad input (InputError, or a SpecError found by the library, named by its key), 3 = numerical failure (NumericalError), 1 = anything else.

#include <exception>
#include <iostream>
#include <new>

#include "command_line.hpp"
#include "commands.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/version.hpp"
#include "vbi/io/parameters.hpp"

namespace {

/// Output that could not be written (a full disk, a closed pipe) is an error, not a success.
void flush_stdout() {
  std::cout.flush();
  if (!std::cout)
    throw vbi::InputError("standard output", "", "cannot write (disk full or closed)");
}

}  // namespace

int main(int argc, char* argv[]) {
  try {
    const vbi::app::CommandLine cl = vbi::app::parse_command_line(argc, argv);
    if (cl.version) {
      std::cout << "vbi " << vbi::version_string << "\n";
      flush_stdout();
      return 0;
    }
    if (cl.help_keys == "markdown") {
      std::cout << vbi::parameter_table_markdown();
      flush_stdout();
      return 0;
    }
    if (cl.help_keys == "text") {
      std::cout << vbi::app::help_text("");
      flush_stdout();
      return 0;
    }
    if (cl.help || cl.command.empty()) {
      std::cout << vbi::app::help_text(cl.command);
      flush_stdout();
      return cl.help ? 0 : 2;
    }
    const int status = vbi::app::run_command(cl);
    flush_stdout();
    return status;
  } catch (const vbi::SpecError& e) {
    std::cerr << "vbi: error: " << vbi::with_key(e).what() << "\n";
    return 2;
  } catch (const vbi::InputError& e) {
    std::cerr << "vbi: error: " << e.what() << "\n";
    return 2;
  } catch (const vbi::NumericalError& e) {
    std::cerr << "vbi: numerical failure: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    // Every input whose cost can be known is refused before it is paid (exit 2): running out of
    // memory is a cost vbi did not foresee.
    std::cerr << "vbi: internal error: out of memory (std::bad_alloc), a cost vbi did not "
                 "estimate before paying it; please report the command that caused it\n";
    return 1;
  } catch (const std::exception& e) {
    // Input errors are InputError or SpecError (exit 2): anything else is a bug in vbi.
    std::cerr << "vbi: internal error: " << e.what()
              << " (a fault of vbi, not of the input; please report the command that caused it)\n";
    return 1;
  }
}
