// SPDX-License-Identifier: MIT
// Keys of `outputs` and `overlays`.
#include "bind.h"

namespace bb::cfg {

void bindVision(Binder &b, VisionConfig &c)
{
	b.key("enabled", c.enabled).def(false)
		.doc("Run the horizon and mark detectors on the camera's frames. What they find is associated with "
		     "the charted aids the pose predicts in view; associated marks snap their symbols (snap_symbols) "
		     "and, with fusion.camera.enabled, update the filter.");
	b.key("every_n_frames", c.every_n_frames).def(1).range(1, 1000)
		.doc("Vision on every n-th frame (1: each). Live, a frame vision cannot take in time is dropped and "
		     "counted; a replay takes the same frames every time.");
	b.key("snap_symbols", c.snap_symbols).def(true)
		.doc("Draw an associated charted aid's symbol where the camera sees it (its detection) instead of "
		     "where the pose projects the chart's position.");
	b.key("mark_position_sigma_m", c.mark_position_sigma_m).def(2.0).range(0, 1000).unit("m")
		.doc("1-sigma of a charted mark's horizontal position (a buoy swings on its mooring; 0.5 for a "
		     "fixed beacon surveyed to ZOC A1): what a mark's ray tells the filter is worth this over its range.");
	b.key("mark_height_sigma_m", c.mark_height_sigma_m).def(1.0).range(0, 100).unit("m")
		.doc("1-sigma of the height of a mark's centre above the sea: the chart gives a height, not the "
		     "body's centre, which the symbol's anchor (half the height) misses by up to a fifth of the body "
		     "for a cone; waves lift it. Its bias is the same every frame, so this is not small.");
	b.key("gate_sigma", c.gate_sigma).def(3.5).range(1, 100)
		.doc("Association gate: a detection is a charted aid's when it lies within this many sigmas of its "
		     "prediction (the pose's uncertainty and the detection's, in pixels); two aids in one gate with "
		     "similar distances leave it unassociated (counted ambiguous).");
}

void bindOverlays(Binder &b, OverlaysConfig &c)
{
	b.key("highlight", c.highlight).def(true)
		.doc("Box and label on each charted aid and AIS target in the picture (name, type, range, bearing; "
		     "ships: SOG, COG, CPA/TCPA).");
	b.key("zoom", c.zoom).def(true).doc("Magnified inset beside targets too small to see (zoom_below_px).");
	b.key("grid", c.grid).def(true)
		.doc("Rectangular grid on the sea surface ahead (dissertation 8.3): grid_cell_m cells, grid_n cells "
		     "each side of its centre grid_ahead_m ahead.");
	b.key("range_rings", c.range_rings).def(true)
		.doc("Range rings on the sea around own ship with bearing lines off the bow (dissertation 8.4).");
	b.key("trajectory", c.trajectory).def(true)
		.doc("Own ship's expected swept path from speed and rate of turn, as wide as her beam (8.5).");
	b.key("horizon", c.horizon).def(true).doc("The geometric horizon line from the fused attitude.");
	b.key("heading_tape", c.heading_tape).def(true).doc("True-bearing tape along the top edge with heading and COG.");
	b.key("state_panel", c.state_panel).def(true)
		.doc("Panel with own ship's position, heading, COG, SOG, fix and the filter's status and sigmas.");
	b.key("palette", c.palette).def(Palette::kDay)
		.doc("Colours for the light on the bridge: day, dusk, night (no white, dimmed; keeps dark adaptation).");
	b.key("attitude_sigma_fade_deg", c.attitude_sigma_fade_deg).def(1.0).range(0.01, 10).unit("deg")
		.doc("World-relative symbols fade, and a banner says why, once the attitude 1-sigma exceeds this. "
		     "1 degree keeps the expected error under about 20 px at 2 km for focal lengths up to 1100 px "
		     "(Table 7: 1 deg costs 6 px mean, 18 px worst at fx 796).");
	b.key("range_ring_spacing_m", c.range_ring_spacing_m).def(150).range(10, 20000).unit("m")
		.doc("Distance between range rings (dissertation: 150 m).");
	b.key("range_ring_count", c.range_ring_count).def(2).range(1, 20).doc("Number of range rings.");
	b.key("bearing_half_angle_deg", c.bearing_half_angle_deg).def(36).range(0, 180).unit("deg")
		.doc("Bearing lines reach this far either side of the bow.");
	b.key("bearing_sections", c.bearing_sections).def(8).range(1, 72)
		.doc("Sections between the bearing lines (8 over +-36 deg: a line every 9 deg).");
	b.key("grid_ahead_m", c.grid_ahead_m).def(500).range(0, 20000).unit("m").doc("Centre of the grid ahead of the camera.");
	b.key("grid_cell_m", c.grid_cell_m).def({100, 25}).range(1, 5000).unit("m")
		.doc("Grid cell along and across the heading (dissertation: 100 x 25 m).");
	b.key("grid_n", c.grid_n).def({3, 10}).range(1, 100)
		.doc("Cells either side of the centre, along and across (dissertation: n_x 3, n_y 10).");
	b.key("trajectory_duration_s", c.trajectory_duration_s).def(120).range(1, 3600).unit("s")
		.doc("How far ahead the predicted track reaches.");
	b.key("zoom_below_px", c.zoom_below_px).def(14).range(1, 500).unit("px")
		.doc("Targets whose projected size is below this get a zoom inset (Table 6: 1 m^2 at 2 km is a "
		     "pixel or two).");
	b.key("zoom_factor", c.zoom_factor).def(4).range(1.5, 16).doc("Magnification of the zoom insets.");
	b.key("zoom_max", c.zoom_max).def(3).range(0, 10).doc("At most this many insets, nearest targets first.");
	b.key("font_px", c.font_px).def(15).range(8, 64).unit("px").doc("Label text size.");
	b.key("ais_max_range_m", c.ais_max_range_m).def(3704).range(100, 100000).unit("m")
		.doc("AIS ships further than this are drawn only when selected or inside the caution zone (2 NM).");
	b.key("cpa_caution_m", c.cpa_caution_m).def(926).range(0, 20000).unit("m")
		.doc("Caution zone: a ship whose CPA is below this within tcpa_caution_s is always drawn, in the "
		     "caution colour (0.5 NM).");
	b.key("tcpa_caution_s", c.tcpa_caution_s).def(1200).range(0, 7200).unit("s").doc("The caution zone's TCPA limit.");
	b.key("safety_text_expiry_s", c.safety_text_expiry_s).def(600).range(10, 86400).unit("s")
		.doc("An AIS safety related text (types 12, 14) stays in the alert banner until it has not been "
		     "heard for this long (10 min); a repeat refreshes it.");
	b.key("safety_text_lines", c.safety_text_lines).def(3).range(1, 10)
		.doc("AIS safety texts shown in the banner at once, the most recently heard first; the rest are "
		     "counted (\"+2 more\").");
	b.key("chart_range_m", c.chart_range_m).def(3000).range(0, 20000).unit("m")
		.doc("The charts' dangers and shore lines within this range inside the camera's field are drawn "
		     "(0: none; docs/OVERLAY.md).");
	b.key("danger_clearance_m", c.danger_clearance_m).def(1).range(0, 50).unit("m")
		.doc("A charted danger shallower than installation.ship.draft_m plus this (or drying, awash, of "
		     "unknown depth) is drawn in the alert colour and named.");
}

void bindDisplay(Binder &b, DisplayOutput &c)
{
	b.key("backend", c.backend).def(DisplayBackend::kAuto)
		.doc("kms: DRM/KMS on the HDMI monitor; offscreen: render into memory (headless, tests); none: do "
		     "not render; auto: kms when a monitor is connected, else offscreen.");
	b.key("connector", c.connector).def("").doc("DRM connector (HDMI-A-1); \"\" = the first connected one.");
}

void bindUdpTarget(Binder &b, UdpTarget &c)
{
	b.key("address", c.address).required().check(isIpAddress, "an IPv4 or IPv6 address")
		.doc("Destination address (unicast, broadcast or multicast).");
	b.key("port", c.port).def(10110).range(1, 65535).doc("Destination UDP port.");
}

void bindNmeaOutput(Binder &b, NmeaOutput &c)
{
	b.key("enabled", c.enabled).def(false).doc("Send bridgebox's own sentences (heading, attitude).");
	b.key("device", c.device).def("").doc("Serial device to write to; \"\" = no serial output.");
	b.key("baud", c.baud_bd).def(4800).range(300, 921600).oneOf({BB_CONFIG_BAUD_RATES}).unit("Bd")
		.doc("Line rate of the serial output (8N1).");
	b.section("udp", c.udp, bindUdpTarget).doc("Also send each sentence as a UDP datagram; absent = no UDP output.");
}

void bindModbus(Binder &b, ModbusOutput &c)
{
	b.key("enabled", c.enabled).def(false).doc("Serve the navigation state as Modbus TCP input registers.");
	b.key("listen_address", c.listen_address).def("0.0.0.0").check(isIpAddress, "an IPv4 or IPv6 address")
		.doc("Local address to listen on; 0.0.0.0 for every interface.");
	b.key("port", c.port).def(502).range(1, 65535).doc("TCP port; 502 is the Modbus TCP port.");
}

void bindRecording(Binder &b, RecordingOutput &c)
{
	b.key("enabled", c.enabled).def(false).doc("Record raw inputs and derived state to MCAP files.");
	b.key("directory", c.directory).def("/var/lib/bridgebox/recordings").check(isAbsolutePath, "an absolute path")
		.doc("Directory of the recordings.");
	b.key("compression", c.compression).def(Compression::kZstd).doc("MCAP chunk compression.");
	b.key("chunk_duration_ms", c.chunk_duration_ms).def(1000).range(50, 60000).unit("ms")
		.doc("Time covered by one MCAP chunk: the unit of compression, and what a power cut can lose.");
	b.key("max_size_mb", c.max_size_mb).def(4096).range(1, 1048576).unit("MB")
		.doc("Total size of the directory; the oldest recordings are deleted beyond it.");
}

void bindOutputs(Binder &b, OutputsConfig &c)
{
	b.section("display", c.display, bindDisplay).doc("The monitor.");
	b.section("nmea", c.nmea, bindNmeaOutput).doc("NMEA 0183 output.");
	b.section("modbus", c.modbus, bindModbus).doc("Modbus TCP server.");
	b.section("recording", c.recording, bindRecording).doc("Recording of whole voyages (MCAP).");
}

} // namespace bb::cfg
