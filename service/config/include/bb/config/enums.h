// SPDX-License-Identifier: MIT
// Enumerated configuration values and their YAML spellings.
//
// Each enum has one EnumTraits<> table: the config loader accepts exactly
// these spellings, the key reference lists them, and enumName() turns a value
// back into its spelling for logs. Adding a value means adding one row here.
#pragma once

namespace bb {

template <class E>
struct EnumEntry {
	E value;
	const char *name;
};

// Specialised below for every configuration enum: `static constexpr
// EnumEntry<E> kEntries[]`, in documentation order.
template <class E>
struct EnumTraits;

// The YAML spelling of @p v ("?" for a value outside the table).
template <class E>
const char *enumName(E v)
{
	for (const auto &e : EnumTraits<E>::kEntries)
		if (e.value == v)
			return e.name;
	return "?";
}

// Other documents (simulator scenarios) declare their enums with it too.
#define BB_CONFIG_ENUM_TRAITS(E, ...)                            \
	template <>                                              \
	struct EnumTraits<E> {                                   \
		static constexpr EnumEntry<E> kEntries[] = {__VA_ARGS__}; \
	}

enum class Parity { kNone, kEven, kOdd };
BB_CONFIG_ENUM_TRAITS(Parity, {Parity::kNone, "none"}, {Parity::kEven, "even"}, {Parity::kOdd, "odd"});

// What an NMEA input carries; decides which decoders see its sentences.
enum class InputRole { kGnss, kHeading, kAis, kLog, kMru, kRadar, kEcdis, kMixed };
BB_CONFIG_ENUM_TRAITS(InputRole, {InputRole::kGnss, "gnss"}, {InputRole::kHeading, "heading"},
		      {InputRole::kAis, "ais"}, {InputRole::kLog, "log"}, {InputRole::kMru, "mru"},
		      {InputRole::kRadar, "radar"}, {InputRole::kEcdis, "ecdis"}, {InputRole::kMixed, "mixed"});

// The sign conventions of a motion sensor's roll, pitch and heave, per port:
// makers differ, and a sign wrong is a horizon tilted the wrong way.
enum class RollPositive { kStarboardDown, kPortDown };
BB_CONFIG_ENUM_TRAITS(RollPositive, {RollPositive::kStarboardDown, "starboard_down"},
		      {RollPositive::kPortDown, "port_down"});
enum class PitchPositive { kBowUp, kBowDown };
BB_CONFIG_ENUM_TRAITS(PitchPositive, {PitchPositive::kBowUp, "bow_up"}, {PitchPositive::kBowDown, "bow_down"});
enum class HeavePositive { kUp, kDown };
BB_CONFIG_ENUM_TRAITS(HeavePositive, {HeavePositive::kUp, "up"}, {HeavePositive::kDown, "down"});

enum class ImuChip { kIcm42688p, kLsm6dsox };
BB_CONFIG_ENUM_TRAITS(ImuChip, {ImuChip::kIcm42688p, "icm42688p"}, {ImuChip::kLsm6dsox, "lsm6dsox"});

enum class CameraBackend { kV4l2, kLibcamera, kReplay, kNone };
BB_CONFIG_ENUM_TRAITS(CameraBackend, {CameraBackend::kV4l2, "v4l2"}, {CameraBackend::kLibcamera, "libcamera"},
		      {CameraBackend::kReplay, "replay"}, {CameraBackend::kNone, "none"});

enum class PixelFormat { kYuyv, kNv12, kMjpeg };
BB_CONFIG_ENUM_TRAITS(PixelFormat, {PixelFormat::kYuyv, "yuyv"}, {PixelFormat::kNv12, "nv12"},
		      {PixelFormat::kMjpeg, "mjpeg"});

// What `record` stores of each camera frame: JPEG (captured MJPEG as it came,
// YUV compressed at record_jpeg_quality), the raw pixels, or nothing.
enum class FrameRecording { kJpeg, kRaw, kOff };
BB_CONFIG_ENUM_TRAITS(FrameRecording, {FrameRecording::kJpeg, "jpeg"}, {FrameRecording::kRaw, "raw"},
		      {FrameRecording::kOff, "off"});

enum class Palette { kDay, kDusk, kNight };
BB_CONFIG_ENUM_TRAITS(Palette, {Palette::kDay, "day"}, {Palette::kDusk, "dusk"}, {Palette::kNight, "night"});

enum class DisplayBackend { kAuto, kKms, kOffscreen, kNone };
BB_CONFIG_ENUM_TRAITS(DisplayBackend, {DisplayBackend::kAuto, "auto"}, {DisplayBackend::kKms, "kms"},
		      {DisplayBackend::kOffscreen, "offscreen"}, {DisplayBackend::kNone, "none"});

enum class Compression { kZstd, kLz4, kNone };
BB_CONFIG_ENUM_TRAITS(Compression, {Compression::kZstd, "zstd"}, {Compression::kLz4, "lz4"},
		      {Compression::kNone, "none"});

// IALA Maritime Buoyage System aid categories, and kLight: a light that is
// no buoy or beacon (a lighthouse, a light on a landmark or standing alone).
enum class AidType {
	kLateralPort,
	kLateralStarboard,
	kPreferredChannelPort,
	kPreferredChannelStarboard,
	kCardinalN,
	kCardinalE,
	kCardinalS,
	kCardinalW,
	kIsolatedDanger,
	kSafeWater,
	kSpecial,
	kEmergencyWreck,
	kLight,
};
BB_CONFIG_ENUM_TRAITS(AidType, {AidType::kLateralPort, "lateral_port"},
		      {AidType::kLateralStarboard, "lateral_starboard"},
		      {AidType::kPreferredChannelPort, "preferred_channel_port"},
		      {AidType::kPreferredChannelStarboard, "preferred_channel_starboard"},
		      {AidType::kCardinalN, "cardinal_n"}, {AidType::kCardinalE, "cardinal_e"},
		      {AidType::kCardinalS, "cardinal_s"}, {AidType::kCardinalW, "cardinal_w"},
		      {AidType::kIsolatedDanger, "isolated_danger"}, {AidType::kSafeWater, "safe_water"},
		      {AidType::kSpecial, "special"}, {AidType::kEmergencyWreck, "emergency_wreck"},
		      {AidType::kLight, "light"});

// IALA buoyage region: A (red to port when entering) or B (the Americas,
// Japan, Korea, the Philippines: red to starboard).
enum class IalaRegion { kA, kB };
BB_CONFIG_ENUM_TRAITS(IalaRegion, {IalaRegion::kA, "A"}, {IalaRegion::kB, "B"});


} // namespace bb
