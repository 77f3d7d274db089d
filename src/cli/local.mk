bin_PROGRAMS += nimbus
nimbus_SOURCES = src/cli/main.c
nimbus_LDADD = libnimbus.la -lm
