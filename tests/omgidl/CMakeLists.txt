# The omgidl schema parser and CDR flattener, checked against the fastddsgen serialisers.
usv_test(test_omgidl SOURCES test_omgidl.cpp DEPS usv_omgidl usv_idl)
