# The same examples built with pkg-config instead of CMake:
#   PKG_CONFIG_PATH=<prefix>/lib/pkgconfig make -C examples
# Cross: make -C examples CC=aarch64-linux-gnu-gcc CXX=aarch64-linux-gnu-g++
PKG_CONFIG ?= pkg-config
CC ?= cc
CXX ?= c++
CFLAGS ?= -O2
CXXFLAGS ?= -O2
FC_CFLAGS := $(shell $(PKG_CONFIG) --cflags fastcorner)
FC_LIBS := $(shell $(PKG_CONFIG) --libs fastcorner)
OUT ?= .

all: $(OUT)/count_corners_c $(OUT)/count_corners_cpp

$(OUT)/count_corners_c: count_corners.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(FC_CFLAGS) -o $@ $< $(FC_LIBS)

$(OUT)/count_corners_cpp: count_corners.cpp
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $(FC_CFLAGS) -o $@ $< $(FC_LIBS)

.PHONY: all
