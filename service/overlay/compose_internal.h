// SPDX-License-Identifier: MIT
// Shared by the composer's files: the frame's geometry (camera pose, local
// level frame, sea surface, horizon) and drawing helpers.
#pragma once

#include <bb/overlay/composer.h>
#include <bb/overlay/palette.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace bb::overlay::detail {

struct Frame {
	const CameraModel *cam = nullptr;
	const OverlaySettings *s = nullptr;
	const MeasureText *measure = nullptr;
	Palette pal;
	Eigen::Matrix3d R_c_e;                // ECEF -> camera
	Eigen::Vector3d p_e_ec;               // camera in ECEF
	Eigen::Matrix3d R_e_n;                // local level (NED) at the camera
	double cam_lat = 0, cam_lon = 0;
	double cam_height_m = 40;             // above the sea surface
	double horizon_m = 20000;             // distance to the geometric horizon
	double heading_rad = 0;               // own ship's, true
	Eigen::Vector3d p_e_sea;              // the sea surface below the camera

	// Camera-frame point of an ECEF point; and its pixel (false if not visible).
	Eigen::Vector3d toCamera(const Eigen::Vector3d &p_e) const { return R_c_e * (p_e - p_e_ec); }
	bool pixel(const Eigen::Vector3d &p_e, Eigen::Vector2d *uv) const;
	// A point on the sea surface, north/east of the camera's nadir.
	Eigen::Vector3d sea(double north_m, double east_m) const;
	// Ship-relative sea point: forward/right (starboard) of the camera's nadir.
	Eigen::Vector3d seaAhead(double ahead_m, double right_m) const;
	// Below the geometric horizon (seen by the camera) at this distance?
	bool beforeHorizon(double distance_m, double target_height_m = 0) const;
};

// A world polyline: sample the segment between ECEF points densely (the
// lens distortion bends straight lines) and keep the visible runs.
void addWorldLine(const Frame &f, const std::vector<Eigen::Vector3d> &pts_e, float width, Rgba colour, DrawList *out);

// A geodetic polyline on the sea at SEA_HEIGHT_M (route_symbols.cpp):
// sampled every STEP_M, cut beyond the horizon, behind the camera and
// outside the lens's field; DASHED in screen-space dashes.
void addSeaPolyline(const Frame &f, const std::vector<OverlayGeoPoint> &pts, double sea_height_m, float width,
		    Rgba colour, bool dashed, DrawList *out, double step_m = 10.0);

void drawSeaGrid(const Frame &f, DrawList *out);
void drawRangeRings(const Frame &f, DrawList *out);
void drawTrajectory(const Frame &f, const OwnShipState &own, DrawList *out);
void drawHorizon(const Frame &f, DrawList *out);
// The planned route (in.route) on the sea, and its panel at the bottom right.
void drawRoute(const Frame &f, const FrameInput &in, DrawList *out);
// The names of the route's waypoints and of the wheel-over point, placed
// by the label placer after the targets' labels.
void labelRoute(const Frame &f, const FrameInput &in, LabelPlacer *labels, DrawList *out);
void drawRoutePanel(const Frame &f, const FrameInput &in, DrawList *out, Box *reserved);
void drawHeadingTape(const Frame &f, const OwnShipState &own, DrawList *out, Box *reserved);
void drawStatePanel(const Frame &f, const FrameInput &in, DrawList *out, Box *reserved);

// A world label beside UV (a symbol of radius R_PX) where the placer finds
// room, with a leader when set off (route_symbols.cpp). False: no room.
bool placeWorldLabel(const Frame &f, LabelPlacer *labels, uint32_t id, const Eigen::Vector2d &uv, float r_px,
		     const std::string &text, float size, Rgba c, DrawList *out);

// Charted lights (light_symbols.cpp): a light's flare colour (S-52) from
// its colour letters; the flare just above a lit target's box, on or off at
// t_s (lightPhaseTime_s()), returning the box it takes; a sectored light's
// sector arcs and limits on the sea.
Rgba lightColour(const Palette &p, const std::string &letters);
Box drawLightFlare(const Frame &f, const OverlayTarget &t, const Box &box, double t_s, DrawList *out);
void drawLightSectors(const Frame &f, const FrameInput &in, DrawList *out);
// AIS aids to navigation (aton_symbols.cpp): the virtual aid's diamond in
// the target's box; whether a target is an aid AIS reports; and the label
// lines of its type 21 flags ("OFF POSITION", "virtual AIS AtoN", "AIS
// AtoN, not charted", "AIS pos. differs 85 m"), each after a newline, or "".
void virtualAidSymbol(const Box &b, float width, Rgba c, DrawList *out);
bool isAisAid(const OverlayTarget &t);
std::string aidFlagLines(const OverlayTarget &t);
// The label just drawn (out->texts.back()) with its line LINE in COLOUR:
// the line is blanked in the label and drawn over it, bold. Nothing if the
// label has no such line.
void colourLabelLine(const Frame &f, const std::string &line, Rgba colour, DrawList *out);

// The AIS safety text banner (safety_banner.cpp): its text (at most
// MAX_LINES texts, then "+k more"), and the banner drawn top centre from
// TOP_PX down, its box in RESERVED.
std::string safetyBannerText(const std::vector<OverlaySafetyText> &msgs, int max_lines, int max_chars);
void drawSafetyBanner(const Frame &f, const FrameInput &in, float top_px, DrawList *out, Box *reserved);

// The chart's dangers and lines (chart_features.cpp): whether a danger is
// in the alert class (dries, awash, covers, depth unknown or shallower
// than SAFETY_DEPTH_M); the shoreline and structure lines on the sea; the
// danger symbols (the alert ones' boxes kept clear of labels); their
// labels, placed after the targets'.
bool dangerAlert(const OverlayDanger &d, double safety_depth_m);
void drawChartLines(const Frame &f, const FrameInput &in, DrawList *out);
void drawChartDangers(const Frame &f, const FrameInput &in, LabelPlacer *labels, DrawList *out);
void labelChartDangers(const Frame &f, const FrameInput &in, LabelPlacer *labels, DrawList *out);

std::string formatRange(double m);   // "850 m", "1.42 NM"
std::string formatSpeedKn(double m_s);

} // namespace bb::overlay::detail
