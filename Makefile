# Two commands do everything on a fresh Debian 12 machine:
#   make demo   -- install what is missing, build, run the demo, tell where its output is
#   make test   -- install what is missing, build, run every test (gtest, plunit, rdflib, rostest)
SHELL := /bin/bash
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
WS := $(ROOT)/.build/ws
OUT := $(ROOT)/.build/demo
ENV := export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$$PATH; source $(WS)/devel/setup.bash
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
DEB_PACKAGES := $(shell sed 's/\#.*//' $(ROOT)/config/debian-packages.txt)
JOBS ?= 2
BUILD_TYPE ?= Release
PKG := $(WS)/src/ontological_planner

.PHONY: demo test deps build benchmark clean

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

build: deps
	@# The workspace's package folder links each entry of the repository (not the repository itself, which
	@# holds the workspace: rosrun would find every executable again below .build), so an edit in the
	@# repository is live at once; CMake compiles the files by their real paths, in the repository.
	@rm -rf $(PKG) && mkdir -p $(PKG) && for entry in $(ROOT)/* $(ROOT)/.ci; do ln -s "$$entry" $(PKG)/; done
	cd $(WS) && export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$$PATH && \
	  catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -j$(JOBS) > $(WS)/build.log 2>&1 || \
	  { tail -40 $(WS)/build.log; echo "build failed: see $(WS)/build.log"; exit 1; }
	@grep -A4 -E "(warning|error):" $(WS)/build.log || true
	@echo "built: $(WS) (log: $(WS)/build.log; $$(grep -c 'warning:' $(WS)/build.log) compiler warnings)"

test: build
	rm -rf $(WS)/build/test_results
	cd $(WS) && $(ENV) && catkin_make run_tests -j1 -DPYTHON_EXECUTABLE=/usr/bin/python3 > $(WS)/test.log 2>&1 || \
	  { tail -40 $(WS)/test.log; echo "tests could not be built or run: see $(WS)/test.log"; exit 1; }
	cd $(WS) && $(ENV) && catkin_test_results --all build/test_results > $(WS)/test_results.txt; status=$$?; \
	  grep -vE '^Summary' $(WS)/test_results.txt | grep -vE ': [0-9]+ tests, 0 errors, 0 failures' | tail -80; \
	  /usr/bin/python3 $(ROOT)/test/report_failures.py $(WS)/build/test_results; \
	  summary=$$(grep '^Summary' $(WS)/test_results.txt); echo "$$summary"; \
	  tests=$$(echo "$$summary" | sed -E 's/Summary: ([0-9]+) tests.*/\1/'); \
	  failed=$$(echo "$$summary" | sed -E 's/.* ([0-9]+) errors, ([0-9]+) failures.*/\1+\2/'); \
	  echo "$$(( tests - (failed) )) passed, $$(( failed )) failed"; \
	  [ "$$status" = 0 ] && [ "$$tests" -gt 0 ]

demo: build
	@mkdir -p $(OUT)
	$(ENV) && $(ROOT)/scripts/demo $(OUT)

benchmark: build
	$(ENV) && $(ROOT)/scripts/benchmark_micro

clean:
	rm -rf $(ROOT)/.build
