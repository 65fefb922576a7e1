# The thesis's final control system (section 5.3, table 5.2): the declared defaults of
# common/control/preset.cpp. Nothing to override.
name: table_5_2
