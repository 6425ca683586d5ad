# Shield-Bot firmware with Debian's arduino-mk. Normally run through deploy/firmware/build.sh,
# which sets OBJDIR outside the source tree and SWARM_ROOT to the repository root.
TARGET         = shieldbot
BOARD_TAG      = uno
ARDUINO_DIR    = /usr/share/arduino
ARDMK_DIR      = /usr/share/arduino
AVR_TOOLS_DIR  = /usr
SWARM_ROOT    ?= $(realpath ../../..)
OBJDIR        ?= $(SWARM_ROOT)/build-firmware/shieldbot
API_MODE      ?= 2
BAUD          ?= 9600
ARDUINO_SKETCHBOOK = $(OBJDIR)/sketchbook
USER_LIB_PATH  = $(OBJDIR)/sketchbook/libraries
ARDUINO_LIBS   =
# Debian's arduino-core WString.cpp uses DECIMAL_DIG, which avr-gcc 5.4's <float.h> defines for
# C99 only, not for C++: take it from the compiler's own macro.
CPPFLAGS      += -DDECIMAL_DIG=__DECIMAL_DIG__
CPPFLAGS      += -I$(SWARM_ROOT)/libs/codecs/include -I$(SWARM_ROOT)/libs/devices/include \
                 -DSHIELDBOT_API_MODE=$(API_MODE) -DSHIELDBOT_BAUD=$(BAUD) -Wall -Wextra
include $(ARDMK_DIR)/Arduino.mk
