#pragma once
// The process's Fast DDS XML profile (duo::app::dds_profile(), chosen by app::run), loaded into
// the participant factory before the first participant (private to the middleware).

namespace duo::services {

//! Loads Fast DDS's own default files (FASTRTPS_DEFAULT_PROFILES_FILE), then the process's
//! profile when it has one and it has not been loaded yet, and makes its default participant
//! profile the factory's default QoS; logs once at info which profile is used and from where.
//! Throws std::invalid_argument ("dds profile PATH (from SOURCE): not valid Fast DDS XML", or
//! the file's problem) when the file is missing or does not load.
void apply_dds_profile();

}  // namespace duo::services
