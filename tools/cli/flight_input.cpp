#include "flight_input.hpp"

#include "args.hpp"

namespace spanbench::cli {

std::unique_ptr<sim::FlightReader> OpenRecordedFlight(const std::string& dir) {
    try {
        return std::make_unique<sim::FlightReader>(dir);
    } catch (const std::runtime_error& e) {
        throw UsageError(dir + ": not a complete recorded flight (" + e.what() + ")");
    }
}

}  // namespace spanbench::cli
