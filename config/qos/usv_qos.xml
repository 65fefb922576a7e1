<?xml version="1.0" encoding="UTF-8"?>
<!--
  QoS profiles of the USV recovery stack (DESIGN.md section 2), loaded by common/dds.
  Topic classes (common/dds/topics.hpp maps each topic to one):
    control  10 Hz control topics: writer reliable (so the recorder's reliable readers match)
             keep-last 200 with a 100 ms heartbeat (a reliable reader's missed sample is
             repaired, not lost); reader best-effort keep-last 1 (act on the newest sample only);
             deadline 150 ms (1.5 periods), automatic liveliness with 1 s lease.
    event    plan/path, mission/state, stinger/state, stinger/command: reliable,
             transient-local (late joiners get the last events), keep-last 32, no deadline.
    health   health, keyed by service, 1 Hz: reliable, transient-local, keep-last 1 per
             service, deadline 3 s per service.
    clock    sim/clock: writer reliable keep-last 200 (100 ms heartbeat), reader best-effort
             keep-last 1.
    recorder reliable keep-last 1000 readers, volatile (control/clock topics) or
             transient-local (event/health topics); no deadline, so they never constrain
             a writer, and keep-last writers never block on them.
  Participants use loopback only: shared memory and UDPv4 on 127.0.0.1, unicast discovery
  to 127.0.0.1 (no multicast), so nothing leaves the machine.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>usv_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>usv_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Discovery is sent to 127.0.0.1 at the ports of participant ids 0..31. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="usv_participant" is_default_profile="true">
      <rtps>
        <name>usv</name>
        <userTransports>
          <transport_id>usv_shm</transport_id>
          <transport_id>usv_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- A vanished participant is dropped after 3 s. -->
            <leaseDuration><sec>3</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- control: 10 Hz control topics -->
    <!-- The writers keep the last 200 samples and announce them every 100 ms, so a reliable
         reader that missed one (the recorder, a synchronous-mode reader, under CPU load or a
         lossy link) gets it repaired instead of lost; the service readers are keep-last 1
         and act on the newest sample only. Keep-last never blocks the writer. -->
    <data_writer profile_name="control_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>200</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>150000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="control_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>150000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- control, synchronous simulation (services started with sync mode): the same as
         control_reader but reliable, so that no tick of the lockstep-equivalent chain is lost -->
    <data_reader profile_name="control_reader_sync">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>150000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- event: plan/path, mission/state, stinger/state, stinger/command -->
    <data_writer profile_name="event_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="event_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- event, synchronous simulation: the event writers whose samples a tick must see
         (sim/auv_fix, stinger/state, stinger/command) wait for acknowledgement in sync mode;
         a 10 ms heartbeat makes the readers acknowledge within a few ms instead of up to
         the default 3 s heartbeat period. -->
    <data_writer profile_name="event_writer_sync">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <initialHeartbeatDelay><sec>0</sec><nanosec>1000000</nanosec></initialHeartbeatDelay>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>

    <!-- health: one topic keyed by service name, 1 Hz -->
    <data_writer profile_name="health_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>3</sec><nanosec>0</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>3</sec><nanosec>0</nanosec></lease_duration>
          <announcement_period><sec>1</sec><nanosec>0</nanosec></announcement_period>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="health_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>3</sec><nanosec>0</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>3</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- clock: sim/clock -->
    <data_writer profile_name="clock_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>200</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="clock_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- recorder: its own deep reliable readers -->
    <data_reader profile_name="recorder_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_reader profile_name="recorder_event_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
