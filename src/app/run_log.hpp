// app/run_log: DIR/run.log, the record of a run: a header (UTC date, the
// command line, the tumble and Kokkos versions, the backend, the host),
// then everything tumble prints on stdout and stderr, and the end date.
// A resumed run appends to it, so the log tells the whole story. Host only.
#pragma once
#include <string>

namespace tumble::app {

// Opens (appending) `path` and copies std::cout and std::cerr into it from
// now until the process ends or another log is opened (a sweep opens one
// per point). Throws OutputError when the file cannot be opened.
void start_run_log(const std::string& path, const std::string& backend);

// Ends the log opened last (its "# ended" line); stdout and stderr go to
// the screen only again. A sweep calls it after each point, so its own
// lines stay out of the points' logs.
void stop_run_log();

// The current UTC time, ISO 8601 ("2026-12-15T15:30:00Z").
std::string utc_now();

}  // namespace tumble::app
