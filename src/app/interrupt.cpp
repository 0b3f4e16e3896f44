// app/interrupt: the SIGINT / SIGTERM flag (see the header).
#include "app/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>

namespace tumble::app {
namespace {

std::atomic<bool> interrupt_flag{false};
extern "C" void on_interrupt(int) { interrupt_flag = true; }

}  // namespace

InterruptGuard::InterruptGuard()
    : previous_interrupt_(std::signal(SIGINT, on_interrupt)), previous_terminate_(std::signal(SIGTERM, on_interrupt)) {}
InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_interrupt_);
  std::signal(SIGTERM, previous_terminate_);
}

bool interrupted() { return interrupt_flag; }

std::string format_number(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace tumble::app
