#pragma once
// One named spdlog logger per component. Under systemd the output is journal-friendly:
// no colour, no timestamp (the journal adds one), and sd-daemon priority prefixes ("<3>").

#include <spdlog/logger.h>

#include <memory>
#include <string>

namespace duo::log {

//! The logger of a component ("planner", "bridge", ...), created on first use, on stderr.
std::shared_ptr<spdlog::logger> get(const std::string& component);

//! Sets the level of every logger, present and future: trace|debug|info|warn|error|off.
//! Throws std::invalid_argument naming the bad level.
void set_level(const std::string& level);

//! True when stderr goes to the systemd journal (JOURNAL_STREAM is ours).
bool under_journal();

}  // namespace duo::log
