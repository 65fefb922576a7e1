# OMG IDL schemas (the "omgidl" of MCAP recordings) and CDR messages decoded by them.
usv_library(usv_omgidl SOURCES omgidl.cpp)
