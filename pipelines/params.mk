# Pipeline parameters. Precedence: command line > examples/$(MODEL)/model.mk > defaults here.

# Which mesh and where its states go.
ifdef INPUT
  MODEL ?= $(basename $(notdir $(INPUT)))
else
  MODEL ?= fandisk
  -include examples/$(MODEL)/model.mk
  INPUT ?= examples/$(MODEL)/$(MODEL).off
endif
OUT ?= out
STATE := $(OUT)/$(MODEL)

# prep-features
LAMBDA ?=
QUADS ?=
DENSITY ?= uniform
FEATURES ?=
FEATURE_ANGLE ?= 30
CORNER_ANGLE ?= 40
MIN_FRAGMENT ?= 0.05
# feature curves ending inside the surface shorter than this many quad edges are dropped
MIN_FEATURE_QUADS ?= 1
# an angle corner must turn over this many local quad edges either side (0: every angle corner)
CORNER_WINDOW ?= 0.5
MIN_FEATURE_SEPARATION ?= 0.05
# feature curves enclosing a region smaller than this many local quad areas are dropped
MIN_REGION_QUADS ?= 0.5
REFINE ?= auto
REFINE_MU ?= 0.25
REPAIR ?= 0
# SEAMS=0: no feature curve is added across tubes and round disks (prep-features --no-tube-seams
# --no-disk-seams); their symmetric QE then depends on the mesh's asymmetry
SEAMS ?= 1
# build-operators
STENCIL_CONDITION ?= 1e4
DEPENDENCE_TOL ?= 1e-4
# curve vertices' fit neighbourhood radius as k R <= CURVE_FIT_RADIUS (0 = grow to 40 points)
CURVE_FIT_RADIUS ?= 0
# solve-qe
SOLVER ?= al-cholmod
QE_MODE ?= auto
# extract-msc
PERSISTENCE ?= 0.01
AMPLITUDE_FLOOR ?= 0.001
# enhance-vibration
VIB_ITERS ?= 10
VIB_OMEGA ?= 0.1
VIB_XI ?= 100
# VIB_STEP_TOL=0 factorises J^T J at every Gauss-Newton step (exact steps, slower)
VIB_STEP_TOL ?= 0.1
# param-relax: RELAX=0 keeps the independent per-cell maps
RELAX ?= 1
# subdivide: SUBDIV=K Catmull-Clark levels (4^K quads per cell of the layout for QUADS);
# SUBDIV=auto: QUADS is the final count, and from 4000 on the layout is for a quarter of it,
# refined once (from 16000 a sixteenth, twice, ...), where that drops no feature
# (prep-features --layout-levels auto);
# RESAMPLE=N an N x N grid per cell (with it, auto plans no level)
SUBDIV ?= auto
RESAMPLE ?= 1
# subdivide: UNTANGLE=0 leaves inverted or badly shaped quads as the layout made them
UNTANGLE ?= 1
# subdivide: DOUBLETS=0 keeps the layout's interior valence-2 vertices (two quads sharing two edges)
DOUBLETS ?= 1
# subdivide: ROTATIONS=0 keeps the layout's edges; else edges turn where that cancels irregular
# vertices, if the quads around keep a scaled Jacobian of ROTATION_QUALITY and stay on the surface
ROTATIONS ?= 1
ROTATION_QUALITY ?= 0.3
# ... then irregular vertices travel to a partner by up to ROTATION_TRAVEL rotations (0: off).
ROTATION_TRAVEL ?= 6
# subdivide: a layout cell alone in more than PILLOW_ANGLE degrees at a corner gets its corner pillowed (360: never)
PILLOW_ANGLE ?= 180
# subdivide: CHORDS=0 leaves curve vertices where the layout put them; else they slide along their
# curves to shorten the chords' gaps, keeping every quad at min(its scaled Jacobian, CHORD_QUALITY)
CHORDS ?= 1
CHORD_QUALITY ?= 0.5
# ALIGN=0 leaves them off the curves' bends; else they slide onto them where that puts more curve
# length on the quad edges (feature alignment), keeping every quad at min(its SJ, ALIGN_QUALITY)
ALIGN ?= 1
ALIGN_QUALITY ?= 0.7
# render: the model's up axis (z for CAD parts, y for most scans) and the view (auto or AZ,EL)
RENDER_UP ?= z
RENDER_VIEW ?= auto

# LAMBDA wins over QUADS, so LAMBDA=-2000 on the command line overrides an example's QUADS.
WAVE_ARGS := $(if $(strip $(LAMBDA)),--lambda $(LAMBDA),$(if $(strip $(QUADS)),--target-quads $(QUADS)))
PREP_ARGS := --mesh $(INPUT) $(WAVE_ARGS) --density $(DENSITY) --feature-angle $(FEATURE_ANGLE) \
  --corner-angle $(CORNER_ANGLE) --min-fragment-length $(MIN_FRAGMENT) \
  --min-feature-quads $(MIN_FEATURE_QUADS) --corner-window $(CORNER_WINDOW) --min-feature-separation $(MIN_FEATURE_SEPARATION) \
  --min-region-quads $(MIN_REGION_QUADS) --refine $(REFINE) \
  --refine-mu $(REFINE_MU) $(if $(filter 1 yes true,$(REPAIR)),--repair) \
  $(if $(filter 0 no false,$(SEAMS)),--no-tube-seams --no-disk-seams) \
  --layout-levels $(if $(and $(filter auto,$(SUBDIV)),$(filter 1,$(RESAMPLE))),auto,0) \
  $(if $(strip $(FEATURES)),--features $(FEATURES))

OPS_ARGS := --max-stencil-condition $(STENCIL_CONDITION) --dependence-tolerance $(DEPENDENCE_TOL) \
  --curve-fit-radius $(CURVE_FIT_RADIUS)
QE_ARGS := --solver $(SOLVER) --mode $(QE_MODE)
MSC_ARGS := --persistence $(PERSISTENCE) --amplitude-floor $(AMPLITUDE_FLOOR)
VIB_ARGS := --iters $(VIB_ITERS) --omega $(VIB_OMEGA) --xi $(VIB_XI) --step-tolerance $(VIB_STEP_TOL)
PARAM_ARGS := $(if $(filter 0 no false,$(RELAX)),--no-relax)
RENDER_ARGS := --up $(RENDER_UP) --view $(RENDER_VIEW)
QUAD_ARGS := --resample $(RESAMPLE) --levels $(if $(and $(filter auto,$(SUBDIV)),$(filter-out 1,$(RESAMPLE))),0,$(SUBDIV)) \
  $(if $(filter 0 no false,$(UNTANGLE)),--no-untangle) \
  $(if $(filter 0 no false,$(DOUBLETS)),--no-doublet-removal) --pillow-angle $(PILLOW_ANGLE) \
  $(if $(filter 0 no false,$(ROTATIONS)),--no-singularity-rotations) --rotation-quality $(ROTATION_QUALITY) --rotation-travel $(ROTATION_TRAVEL) \
  $(if $(filter 0 no false,$(CHORDS)),--no-chord-balance) --chord-quality $(CHORD_QUALITY) \
  $(if $(filter 0 no false,$(ALIGN)),--no-curve-align) --align-quality $(ALIGN_QUALITY)

.PHONY: help
help:
	@echo "Variables (current value):"
	@echo "  MODEL=$(MODEL)  INPUT=$(INPUT)  OUT=$(OUT)"
	@echo "  LAMBDA=$(LAMBDA)  QUADS=$(QUADS)  DENSITY=$(DENSITY)  FEATURES=$(FEATURES)"
	@echo "  FEATURE_ANGLE=$(FEATURE_ANGLE)  CORNER_ANGLE=$(CORNER_ANGLE)  MIN_FRAGMENT=$(MIN_FRAGMENT)  MIN_FEATURE_QUADS=$(MIN_FEATURE_QUADS)  CORNER_WINDOW=$(CORNER_WINDOW)  MIN_FEATURE_SEPARATION=$(MIN_FEATURE_SEPARATION)  MIN_REGION_QUADS=$(MIN_REGION_QUADS)"
	@echo "  STENCIL_CONDITION=$(STENCIL_CONDITION)  DEPENDENCE_TOL=$(DEPENDENCE_TOL)  CURVE_FIT_RADIUS=$(CURVE_FIT_RADIUS)  SOLVER=$(SOLVER)  QE_MODE=$(QE_MODE)  PERSISTENCE=$(PERSISTENCE)  AMPLITUDE_FLOOR=$(AMPLITUDE_FLOOR)"
	@echo "  REFINE=$(REFINE)  REFINE_MU=$(REFINE_MU)  REPAIR=$(REPAIR)  SEAMS=$(SEAMS)  VIB_ITERS=$(VIB_ITERS)  VIB_OMEGA=$(VIB_OMEGA)  VIB_XI=$(VIB_XI)  VIB_STEP_TOL=$(VIB_STEP_TOL)  RELAX=$(RELAX)  SUBDIV=$(SUBDIV)  RESAMPLE=$(RESAMPLE)  UNTANGLE=$(UNTANGLE)  DOUBLETS=$(DOUBLETS)  ROTATIONS=$(ROTATIONS)  ROTATION_QUALITY=$(ROTATION_QUALITY)  ROTATION_TRAVEL=$(ROTATION_TRAVEL)  PILLOW_ANGLE=$(PILLOW_ANGLE)  CHORDS=$(CHORDS)  CHORD_QUALITY=$(CHORD_QUALITY)  ALIGN=$(ALIGN)  ALIGN_QUALITY=$(ALIGN_QUALITY)  RENDER_UP=$(RENDER_UP)  RENDER_VIEW=$(RENDER_VIEW)"
	@echo "Targets: all (default), $(STATE)/<stage> for stage in $(STAGES), test, build, deps, clean"
