// SPDX-License-Identifier: MIT
// What every bridgebox recording starts with (session clock pair, the
// configuration in force) and its input channels, shared by `record` and
// `run` so that both write the same file a replay reads (docs/RECORDING.md).
#pragma once

#include <bb/config/config_types.h>
#include <bb/log/mcap_writer.h>

#include <string>

namespace bb::live {

// `version` is the program's ("bridgebox 0.1.0 (abc123)"): the header's library
// field and the session record name it.
mcap::WriterOptions recordingWriterOptions(const Config &cfg, const std::string &version);
// The bb.session and bb.config metadata records.
void addRecordingMetadata(mcap::Writer &w, const Config &cfg, const std::string &config_path,
			  const std::string &version);
// Channel ids, or -errno.
int addSerialChannel(mcap::Writer &w, const SerialPortConfig &c);
int addUdpChannel(mcap::Writer &w, const UdpInputConfig &c);
int addImuChannel(mcap::Writer &w, const ImuConfig &c);
int addCameraChannel(mcap::Writer &w, const CameraSensorConfig &c);

} // namespace bb::live
