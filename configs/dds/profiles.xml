<?xml version="1.0" encoding="UTF-8"?>
<!--
  taugait's Fast DDS 2.9 profiles. Compiled into every taugait binary as the default; a file given
  with the option dds-profiles FILE (or TAUGAIT_DDS_PROFILES_FILE) is loaded on top of it.

  Participant profiles (pick one with the option dds-profile NAME or TAUGAIT_DDS_PROFILE; default loopback):
    loopback          one host: UDPv4 restricted to 127.0.0.1, plus shared memory for user data.
                      Discovery stays on UDP (visible to tshark) and goes to the SPDP multicast
                      group and to 127.0.0.1 unicast (16 participant ids), so it also works where
                      lo has no multicast. Every participant and tool on the host must use it: Fast DDS
                      2.9 cannot match asymmetric whitelists (docs/dds.md 1).
    lan               several hosts: simple discovery by multicast on every interface.
    discovery-server  clients of a `fastdds discovery` server. The server address comes from
                      TAUGAIT_DISCOVERY_SERVER=host:port (taugait fills it in; tools become
                      SUPER_CLIENTs so that they see every topic).
    loopback-udp      loopback without shared memory: every byte on UDP 127.0.0.1.
  Any of them takes DDS Security with the option security-dir DIR (scripts/make_certs.sh).

  Data writer/reader profiles, one pair per QoS role of idl/include/taugait/msg/topics.hpp.
  Ownership strengths are set per writer in code (sim < bridge).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>taugait_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>taugait_udp</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>taugait_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="loopback" is_default_profile="true">
      <rtps>
        <name>taugait</name>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>239.255.0.1</address></udpv4></locator>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <!-- Discovery (SPDP and EDP) stays on UDP so tshark can witness it; user data uses SHM. -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <!-- A participant hears of one started after it at once, but the newcomer hears of it
               only at its next announcement: every 0.5 s instead of Fast DDS's 3 s, so a
               recorder or viewer started first sees a new simulator's topics within 0.5 s. -->
          <discovery_config>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>taugait_udp_loopback</transport_id>
          <transport_id>taugait_shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="lan">
      <rtps>
        <name>taugait</name>
        <userTransports>
          <transport_id>taugait_udp</transport_id>
          <transport_id>taugait_shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="discovery-server">
      <rtps>
        <name>taugait</name>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>taugait_udp</transport_id>
          <transport_id>taugait_shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- loopback-udp: loopback without shared memory, so every byte between participants crosses
         UDP on 127.0.0.1 where tshark can witness it (the DDS Security tests use it to show that
         joint values never travel in the clear). -->
    <participant profile_name="loopback-udp">
      <rtps>
        <name>taugait</name>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>239.255.0.1</address></udpv4></locator>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <discovery_config>  <!-- as in loopback -->
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>taugait_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- command: 160 Hz joint commands. Deadline 12.5 ms = 2 periods: a dead writer is noticed, and
         exclusive ownership handed on, within 3 control periods (measured: tests/integration/test_hotswap). -->
    <data_writer profile_name="command_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>12500000</nanosec></period></deadline>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <ownershipStrength><value>10</value></ownershipStrength>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="command_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>12500000</nanosec></period></deadline>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- state: joint states and odometry; the simulator and the bridge take turns owning it. -->
    <data_writer profile_name="state_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>12500000</nanosec></period></deadline>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <ownershipStrength><value>10</value></ownershipStrength>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="state_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>12500000</nanosec></period></deadline>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- lockstep: a lock-step simulator and its peer, one command answered by one state. Reliable and
         keep-all, so nothing is lost or resent by hand (a resent command would step the world twice;
         a writer more than 256 samples ahead of its reader blocks, up to 1 s); no deadline,
         since a lock-step world has no period; exclusive ownership as on the real-time topics.
         A short heartbeat: a lost sample is repaired in milliseconds, not at the 3 s default. -->
    <data_writer profile_name="lockstep_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <ownershipStrength><value>10</value></ownershipStrength>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="lockstep_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- reliable: genomes, evaluation requests and results. Keep all, bounded. -->
    <data_writer profile_name="reliable_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>5</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="reliable_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- latched: run progress, champion and the ROS mirror rt/robot_description (as
         robot_state_publisher offers it); late joiners get the last sample. -->
    <data_writer profile_name="latched_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="latched_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- ros_stream: the ROS 2 mirrors rt/joint_states and rt/tf, with ROS 2's default QoS
         (rclcpp::QoS(10): reliable, volatile, keep last 10, shared ownership), so that stock
         RViz2, robot_state_publisher and foxglove_bridge readers match. A reliable writer also
         serves best-effort (sensor-data QoS) readers. Keep-last never blocks the writer. -->
    <data_writer profile_name="ros_stream_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="ros_stream_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- presence: worker status; liveliness tells when a worker is gone. -->
    <data_writer profile_name="presence_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec><nanosec>0</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="presence_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
