# Transfer functions and participating material (owner: transfer).
nimbusinclude_HEADERS += include/nimbus/transfer.h include/nimbus/material.h
