// SPDX-License-Identifier: MIT
// What every bridgebox recording starts with (session clock pair, the
// configuration in force) and its input channels, shared by `record` and
// `run` so that both write the same file a replay reads (docs/RECORDING.md).
#pragma once

#include <bb/config/config_types.h>
#include <bb/log/mcap_writer.h>

#include <string>

namespace bb::app {

mcap::WriterOptions recordingWriterOptions(const Config &cfg);
// The bb.session and bb.config metadata records.
void addRecordingMetadata(mcap::Writer &w, const Config &cfg, const std::string &config_path);
// Channel ids, or -errno.
int addSerialChannel(mcap::Writer &w, const SerialPortConfig &c);
int addUdpChannel(mcap::Writer &w, const UdpInputConfig &c);
int addImuChannel(mcap::Writer &w, const ImuConfig &c);
int addCameraChannel(mcap::Writer &w, const CameraSensorConfig &c);

} // namespace bb::app
