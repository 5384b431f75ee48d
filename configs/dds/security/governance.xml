<?xml version="1.0" encoding="UTF-8"?>
<!--
  taugait's DDS Security governance (signed by scripts/make_certs.sh into governance.smime).
  Every participant must authenticate (no unauthenticated participants) and hold permissions
  (join access control). The topics that move the robot, joint_command and joint_state, are
  encrypted and access-controlled. Every other topic is access-controlled and signed: each
  submessage carries a MAC, and with ORIGIN_AUTHENTICATION also one MAC per receiving reader,
  so a reader that holds the writer's key still cannot forge to the others; the payload stays
  readable in Wireshark. Secure discovery (SEDP) and liveliness are encrypted for every topic.

  On Debian's Fast DDS 2.9.1 these kinds alone do not stop a forgery: 2.9.1 takes a clear
  (unwrapped) submessage on a protected endpoint. Every secured taugait participant therefore
  drops such submessages before Fast DDS sees them (libs/dds, RtpsGuard), which relies on
  every topic rule here having metadata protection; `taugait security check` refuses a rule
  with NONE, and data protection SIGN, which 2.9.1 delivers no sample of. docs/security.md
  says what holds and what an observer still learns: SPDP (participant GUIDs, names and
  locators, the identity certificate's subject) and the authentication handshake (the
  certificates and the permissions document) stay in the clear, as the DDS Security spec has it.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>rt/taugait/joint_*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT_WITH_ORIGIN_AUTHENTICATION</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN_WITH_ORIGIN_AUTHENTICATION</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
