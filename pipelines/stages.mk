# One target per stage: its state directory. A stage reruns when its input state, its binary or
# its parameters (recorded in $(STATE)/.params/<stage>) change.

# Vibration enhancement is optional: until enhance-vibration exists, extract-msc reads the QE.
STAGES := prep ops qe $(if $(wildcard apps/enhance-vibration/main.cpp),vib) msc param quad
MSC_INPUT := $(if $(filter vib,$(STAGES)),vib,qe)
EXE_prep := prep-features
EXE_ops := build-operators
EXE_qe := solve-qe
EXE_vib := enhance-vibration
EXE_msc := extract-msc
EXE_param := param-relax
EXE_quad := subdivide

# The products beside the states: the mesh files (copied from the quad state), the quality
# report and the pictures, once their executables exist.
HAVE_REPORT := $(wildcard apps/mesh-report/main.cpp)
HAVE_RENDER := $(wildcard apps/render/main.cpp)
MESH_FILES := $(addprefix $(STATE)/quad.,obj ply vtu msh inp)
PRODUCTS := $(MESH_FILES) $(if $(HAVE_REPORT),$(STATE)/report.json) \
  $(if $(HAVE_RENDER),$(addprefix $(STATE)/,qe.png density.png msc.png quad.png))

stage_exists = $(wildcard apps/$(EXE_$(1))/main.cpp)
FIRST_MISSING := $(firstword $(foreach s,$(STAGES),$(if $(call stage_exists,$(s)),,$(s))))
# The stages before the first one that is not built yet.
BUILT_STAGES := $(shell s=""; for x in $(STAGES); do [ "$$x" = "$(FIRST_MISSING)" ] && break; s="$$s $$x"; done; echo $$s)
LAST_BUILT := $(lastword $(BUILT_STAGES))

# Rewrites $(STATE)/.params/<stage> only when the arguments changed, so make sees the change.
params_file = $(STATE)/.params/$(1)
record_params = $(shell mkdir -p $(STATE)/.params && \
  { printf '%s\n' "$(2)" | cmp -s - $(call params_file,$(1)) || printf '%s\n' "$(2)" > $(call params_file,$(1)); })

ifeq ($(filter test build deps configure clean-build help,$(MAKECMDGOALS)),)
  $(call record_params,prep,$(PREP_ARGS))
  $(call record_params,ops,$(OPS_ARGS))
  $(call record_params,qe,$(QE_ARGS))
  $(call record_params,vib,$(VIB_ARGS))
  $(call record_params,msc,$(MSC_ARGS))
  $(call record_params,param,$(PARAM_ARGS))
  $(call record_params,quad,$(QUAD_ARGS))
  $(call record_params,render,$(RENDER_ARGS))
endif

.PHONY: all clean
all: $(if $(LAST_BUILT),$(STATE)/$(LAST_BUILT)) $(if $(FIRST_MISSING),,$(PRODUCTS))
ifneq ($(FIRST_MISSING),)
	@echo "pipeline: $(MODEL): ran $(BUILT_STAGES); stage '$(FIRST_MISSING)' ($(EXE_$(FIRST_MISSING))) is not built yet, stopping there. States are in $(STATE)/"
else
	@echo "pipeline: $(MODEL): done; quad.{obj,ply,vtu,msh,inp}$(if $(HAVE_REPORT), and report.json) in $(STATE)/"
	$(if $(HAVE_REPORT),@cat $(STATE)/report.txt)
endif

clean:
	rm -rf $(STATE)

$(BIN)/%: | build
	@test -x $@ || { echo "pipeline: $@ was not built" >&2; exit 1; }

$(STATE)/prep: $(INPUT) $(call params_file,prep) $(BIN)/prep-features $(if $(strip $(FEATURES)),$(FEATURES))
	$(BIN)/prep-features $(PREP_ARGS) --out $@
	@touch $@

$(STATE)/ops: $(STATE)/prep $(call params_file,ops) $(BIN)/build-operators
	$(BIN)/build-operators --in $< --out $@ $(OPS_ARGS)
	@touch $@

$(STATE)/qe: $(STATE)/ops $(call params_file,qe) $(BIN)/solve-qe
	$(BIN)/solve-qe --in $< --out $@ $(QE_ARGS)
	@touch $@

$(STATE)/vib: $(STATE)/qe $(call params_file,vib) $(BIN)/enhance-vibration
	$(BIN)/enhance-vibration --in $< --out $@ $(VIB_ARGS)
	@touch $@

$(STATE)/msc: $(STATE)/$(MSC_INPUT) $(call params_file,msc) $(BIN)/extract-msc
	$(BIN)/extract-msc --in $< --out $@ $(MSC_ARGS)
	@touch $@

$(STATE)/param: $(STATE)/msc $(call params_file,param) $(BIN)/param-relax
	$(BIN)/param-relax --in $< --out $@ $(PARAM_ARGS)
	@touch $@

$(STATE)/quad: $(STATE)/param $(call params_file,quad) $(BIN)/subdivide
	$(BIN)/subdivide --in $< --out $@ $(QUAD_ARGS)
	@touch $@

$(MESH_FILES): $(STATE)/quad.%: $(STATE)/quad
	cp $</quad.$* $@

$(STATE)/report.json: $(STATE)/quad $(BIN)/mesh-report
	$(BIN)/mesh-report --in $< --out $@ > $(STATE)/report.txt

$(STATE)/qe.png: $(STATE)/msc $(call params_file,render) $(BIN)/render
	$(BIN)/render --in $< --what qe --out $@ --quiet $(RENDER_ARGS)
$(STATE)/msc.png: $(STATE)/msc $(call params_file,render) $(BIN)/render
	$(BIN)/render --in $< --what msc --out $@ --quiet $(RENDER_ARGS)
$(STATE)/density.png: $(STATE)/prep $(call params_file,render) $(BIN)/render
	$(BIN)/render --in $< --what density --out $@ --quiet $(RENDER_ARGS)
$(STATE)/quad.png: $(STATE)/quad $(call params_file,render) $(BIN)/render
	$(BIN)/render --in $< --what quad --out $@ --quiet $(RENDER_ARGS)
