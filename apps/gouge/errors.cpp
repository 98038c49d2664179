// SPDX-License-Identifier: MIT
// The one mapper of the libraries' exceptions to the command line's (errors.hpp).
#include "errors.hpp"

#include <cerrno>
#include <cstring>

#include <gouge/dem/errors.hpp>
#include <gouge/slider/errors.hpp>

#include <gouge/io/dem_scene.hpp>

namespace gouge::cli {

void with_errors(const std::string& context, const std::function<void()>& f, const std::filesystem::path* writing_into) {
  try {
    f();
  } catch (const InputError&) {
    throw;
  } catch (const RunFailure&) {
    throw;
  } catch (const io::OutputError&) {
    throw;
  } catch (const slider::InvalidParameter& e) {
    throw from_invalid(e);
  } catch (const dem::InvalidParameter& e) {
    throw io::scene_error(e);
  } catch (const slider::SolverFailure& e) {
    throw RunFailure(e.what());
  } catch (const dem::PhysicsFailure& e) {
    throw RunFailure(e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    if (writing_into) throw RunFailure("writing into '" + writing_into->string() + "' failed: " + e.code().message());
    if (context.empty()) throw;
    throw RunFailure(context + ": " + e.what());
  } catch (const std::exception& e) {
    if (writing_into) {
      const int err = errno;
      throw RunFailure("writing into '" + writing_into->string() + "' failed: " + e.what() +
                       (err != 0 ? std::string(" (") + std::strerror(err) + ")" : std::string()));
    }
    if (context.empty()) throw;
    throw RunFailure(context + ": " + e.what());
  }
}

}  // namespace gouge::cli
