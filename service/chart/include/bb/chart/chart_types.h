// SPDX-License-Identifier: MIT
// The plain model of a loaded S-57 ENC cell (docs/CHART.md): the aids to
// navigation with their lights, the dangers, the shoreline and structures,
// the data-quality areas and the cell's metadata. No GDAL type appears here;
// the loader (chart_loader.h) fills these structs and nothing else does.
//
// Positions are WGS-84 latitude/longitude in degrees (S-57 ENCs are WGS-84,
// DSPM_HDAT 2), heights in metres above the chart's vertical datum, angles
// true (clockwise from north) in degrees. NAN means "the chart does not say".
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <string>
#include <vector>

namespace bb::chart {

struct LatLon {
	double lat_deg = NAN;
	double lon_deg = NAN;
};

// One line or ring of a geometry. Rings repeat their first vertex last (as
// GDAL gives them); hole is true for the inner rings of a polygon.
struct GeometryPart {
	std::vector<LatLon> points;
	bool hole = false;
};

enum class GeometryKind : uint8_t { kPoint, kLine, kArea };

struct Geometry {
	GeometryKind kind = GeometryKind::kPoint;
	std::vector<GeometryPart> parts; // kPoint: one part with one point
};

// Where a feature's height_m came from.
enum class HeightSource : uint8_t {
	kHeight,  // S-57 HEIGHT (top of the object above the height datum)
	kVerclr,  // VERCLR, vertical clearance (bridges, overhead structures)
	kElevat,  // ELEVAT (land, coastline)
	kLight,   // the HEIGHT of a light attached to the structure
	kDefault, // the chart is silent: the class default of docs/CHART.md
};

// The identity every feature carries.
struct FeatureId {
	std::string object_class; // S-57 acronym = GDAL layer name: "BOYLAT"
	std::string lnam;         // long name, 16 hex digits (AGEN, FIDN, FIDS)
	uint32_t rcid = 0;        // record id within the cell
	std::string objnam;       // OBJNAM, "" when not charted
};

// The S-57 light characteristics (LIGHTS); empty/NAN/0 when not charted.
struct LightCharacter {
	std::string colour;       // COLOUR list as charted: "1", "3,4"
	int litchr = 0;           // LITCHR: 1 fixed, 2 flashing, 4 quick, 7 isophase, ...
	std::string siggrp;       // SIGGRP: "(1)", "(2+1)"
	double sigper_s = NAN;    // SIGPER, period of the whole sequence
	double sectr1_deg = NAN;  // SECTR1, from seaward, true
	double sectr2_deg = NAN;  // SECTR2
	double valnmr_nmi = NAN;  // VALNMR, nominal range
	double height_m = NAN;    // HEIGHT of the light above the height datum
	double orient_deg = NAN;  // ORIENT (directional lights)
};

// An aid to navigation: a buoy (BOY*), beacon (BCN*), light (LIGHTS),
// daymark or topmark (DAYMAR, TOPMAR) or a landmark (LNDMRK).
struct Aid {
	FeatureId id;
	LatLon position;             // the point; the centroid for a line/area LNDMRK
	std::string colour;          // COLOUR list as charted
	std::string colpat;          // COLPAT list as charted
	int category = 0;            // CATLAM (lateral), CATCAM (cardinal), CATSPM list's first (special), CATLMK; 0 none
	int shape = 0;               // BOYSHP or BCNSHP; 0 none
	bool conspicuous = false;    // CONVIS == 1 (visually conspicuous)
	double height_m = NAN;       // see height_source
	HeightSource height_source = HeightSource::kDefault;
	LightCharacter light;        // LIGHTS only
	// Lights, daymarks and topmarks on this structure (indices into
	// Cell::aids), and the structure a light/mark stands on (-1 none).
	std::vector<int> attached;
	int structure = -1;
	// Every charted attribute as text: integers in decimal, reals in
	// shortest round-trip form with ".0" for whole numbers ("4.0", "3.3"),
	// lists comma-separated. Unset attributes are absent.
	std::map<std::string, std::string> attributes;
};

// WRECKS, OBSTRN, UWTROC.
struct Danger {
	FeatureId id;
	Geometry geometry;
	double valsou_m = NAN; // VALSOU, depth over the danger (negative: dries)
	int watlev = 0;        // WATLEV: 1 partly submerged, 2 always dry, 3 always under, 4 covers/uncovers, 5 awash
	int expsou = 0;        // EXPSOU: 1 within the depth area, 2 shoaler, 3 deeper
	int category = 0;      // CATWRK or CATOBS
};

// COALNE, SLCONS, LNDARE, PONTON, BRIDGE: what the projection draws as
// outlines.
struct Shape {
	FeatureId id;
	Geometry geometry;
	double height_m = 0.0;
	HeightSource height_source = HeightSource::kDefault;
};

// M_QUAL: one area of the data-quality meta object.
struct QualityArea {
	FeatureId id;
	Geometry geometry;
	int catzoc = 0; // CATZOC: 1 A1, 2 A2, 3 B, 4 C, 5 D, 6 U (not assessed); 0 not charted
};

// From the DSID record (after the updates: EDTN/UPDN/ISDT of the last update applied).
struct CellMetadata {
	std::string path;         // the file that was opened (the base cell .000)
	std::string dsnm;         // DSID_DSNM, "US5WA22M.000"
	std::string edition;      // DSID_EDTN, "40"
	std::string update;       // DSID_UPDN, "4" ("0" for the base cell alone)
	std::string issue_date;   // DSID_ISDT, "20200626" (of the last update applied)
	std::string update_application_date; // DSID_UADT
	int agency = 0;           // DSID_AGEN
	int compilation_scale = 0; // DSPM_CSCL, 1:N
	int height_units = 1;     // DSPM_HUNI: 1 metres (the loader converts 2 feet to metres)
	// MARSYS of the cell's first M_NSYS area: 1 IALA A, 2 IALA B, 9 none,
	// 10 other; 0 when the cell has no M_NSYS.
	int marsys = 0;
};

struct Cell {
	CellMetadata meta;
	// Features per GDAL layer (S-57 object class) in GDAL's layer order, as
	// `ogrinfo -al -so` counts them (a multipoint sounding record is one
	// feature; the primitive layers IsolatedNode ... Face count 0).
	std::vector<std::pair<std::string, uint64_t>> feature_counts;
	std::vector<Aid> aids;          // in the order of aidCsvClasses(), then RCID
	std::vector<Danger> dangers;
	std::vector<Shape> shapes;
	std::vector<QualityArea> quality;
	// Features read but not kept because a value was absurd (a position
	// outside [-90, 90] x [-180, 180], not finite, an empty geometry).
	uint64_t rejected_features = 0;
	std::vector<std::string> warnings; // GDAL warnings and rejections, "RECORD: text"
};

struct ChartSet {
	std::vector<Cell> cells;
};

} // namespace bb::chart
