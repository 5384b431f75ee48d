#include <taugait/dds/profiles.hpp>

#include <taugait/config/input_file.hpp>
#include <taugait/dds/security_check.hpp>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>
#include <tinyxml2.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

namespace taugait::embedded {
std::string_view dds_profiles_xml();
}

namespace taugait::dds {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

std::mutex g_mutex;
std::vector<std::string> g_participant_profiles;
std::set<std::string> g_loaded_files;
std::set<std::string> g_defined;  // "<element> <profile_name>" of everything loaded
bool g_embedded_loaded = false;

// Collects <participant profile_name="..."> so errors can list what exists, and refuses a profile
// (participant, data_writer, data_reader, topic) or transport id that is already defined: Fast DDS
// keeps the first definition and ignores the second, so a redefinition would silently not apply.
void collect_names(const std::string& xml, const std::string& origin) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw DdsError("DDS profiles " + origin + " is not well-formed XML: " + doc.ErrorStr());
  }
  auto* root = doc.RootElement();
  const tinyxml2::XMLElement* profiles = root ? root->FirstChildElement("profiles") : nullptr;
  if (root && std::string_view(root->Name()) == "profiles") profiles = root;
  if (!profiles) throw DdsError("DDS profiles " + origin + " has no <profiles> element");
  std::set<std::string> here;
  auto define = [&](const char* element, const char* name) {
    const std::string key = std::string(element) + " " + name;
    if (g_defined.count(key)) {
      throw DdsError("DDS profiles " + origin + ": " + element + " profile '" + name +
                     "' is defined already (taugait's built-in profiles, or an earlier file); Fast DDS would keep "
                     "the first and ignore this one: give it another name and select that");
    }
    here.insert(key);
  };
  for (const char* element : {"participant", "data_writer", "data_reader", "topic"}) {
    for (auto* p = profiles->FirstChildElement(element); p; p = p->NextSiblingElement(element)) {
      if (const char* n = p->Attribute("profile_name")) define(element, n);
    }
  }
  if (auto* transports = profiles->FirstChildElement("transport_descriptors")) {
    for (auto* t = transports->FirstChildElement("transport_descriptor"); t;
         t = t->NextSiblingElement("transport_descriptor")) {
      if (auto* id = t->FirstChildElement("transport_id"); id && id->GetText()) define("transport", id->GetText());
    }
  }
  g_defined.insert(here.begin(), here.end());
  for (auto* p = profiles->FirstChildElement("participant"); p; p = p->NextSiblingElement("participant")) {
    if (const char* n = p->Attribute("profile_name")) {
      if (std::find(g_participant_profiles.begin(), g_participant_profiles.end(), n) == g_participant_profiles.end()) {
        g_participant_profiles.emplace_back(n);
      }
    }
  }
}

void load_string(const std::string& xml, const std::string& origin) {
  collect_names(xml, origin);
  auto rc = fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_string(xml.c_str(), xml.size());
  if (rc != ReturnCode_t::RETCODE_OK) {
    throw DdsError("Fast DDS rejected the profiles in " + origin + " (see its log above)");
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

void load_profiles(const DdsOptions& options) {
  std::lock_guard lock(g_mutex);
  if (!g_embedded_loaded) {
    load_string(std::string(embedded::dds_profiles_xml()), "(embedded configs/dds/profiles.xml)");
    g_embedded_loaded = true;
  }
  if (options.profiles_file) {
    const std::string path = options.profiles_file->string();
    if (g_loaded_files.count(path)) return;
    load_string(config::read_input_file_or_throw<DdsError>(path, config::kMaxConfigBytes, "DDS profiles file"),
                "file '" + path + "'");
    g_loaded_files.insert(path);
  }
}

std::vector<std::string> participant_profile_names() {
  std::lock_guard lock(g_mutex);
  return g_participant_profiles;
}

ServerAddress parse_server_address(const std::string& text) {
  ServerAddress a;
  const auto colon = text.rfind(':');
  a.host = text.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = text.substr(colon + 1);
    unsigned v = 0;
    auto [ptr, ec] = std::from_chars(port.data(), port.data() + port.size(), v);
    if (ec != std::errc() || ptr != port.data() + port.size() || v == 0 || v > 65535) {
      throw DdsError("discovery server address '" + text + "': '" + port + "' is not a port");
    }
    a.port = static_cast<std::uint16_t>(v);
  }
  if (a.host.empty()) throw DdsError("discovery server address '" + text + "' has no host");
  return a;
}

namespace {

// The builtin security plugins' properties (docs/dds.md 5), from the security directory.
void add_security(fdds::DomainParticipantQos& qos, const std::filesystem::path& given, const std::string& role,
                  std::uint32_t domain) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(given, ec))
    throw DdsError("DDS Security: '" + given.string() + "' is not a directory (make one with scripts/make_certs.sh)");
  const fs::path dir = role_directory(given, role);
  // A participant's directory never holds the CA's key: whoever has it can mint any identity.
  if (fs::exists(dir / "ca.key.pem", ec))
    throw DdsError("DDS Security: '" + dir.string() +
                   "' holds the CA's private key (ca.key.pem); refusing to run with it. Give each host the "
                   "directory scripts/make_certs.sh made for its role (DIR/<role> or DIR/all-roles) and keep DIR/ca "
                   "offline");
  auto file = [&](const std::string& name) {
    const fs::path p = fs::absolute(dir / name);
    if (!fs::exists(p)) {
      throw DdsError("DDS Security: '" + p.string() + "' is missing (make the directory with scripts/make_certs.sh" +
                     (role.empty() ? "" : "; role '" + role + "'") + ")");
    }
    if (const std::string problem = config::regular_file_problem(p, "DDS Security file"); !problem.empty())
      throw DdsError("DDS Security: " + problem);
    return "file://" + p.string();
  };
  auto& props = qos.properties().properties();
  // Fast DDS announces the host name, user name and process id in the clear SPDP
  // ("fastdds.physical_data.*"); a secured participant keeps them to itself.
  props.erase(std::remove_if(props.begin(), props.end(),
                             [](const auto& p) { return p.name().rfind("fastdds.physical_data.", 0) == 0; }),
              props.end());
  const std::string pki = "dds.sec.auth.builtin.PKI-DH.", ac = "dds.sec.access.builtin.Access-Permissions.";
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back(pki + "identity_ca", file("ca.cert.pem"));
  props.emplace_back(pki + "identity_certificate", file(role + ".cert.pem"));
  props.emplace_back(pki + "private_key", file(role + ".key.pem"));
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back(ac + "permissions_ca", file("ca.cert.pem"));
  props.emplace_back(ac + "governance", file("governance.smime"));
  props.emplace_back(ac + "permissions", file("permissions.smime"));
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  // The plugins' own refusals say little ("initialization error"); check first and say why.
  require_usable_identity(dir, role, domain);
}

// A multicast initial peer written without a port (the loopback profiles' 239.255.0.1) means the
// standard SPDP multicast group: that address at the domain's well-known port (PB + DG * domain
// + d0, 7400 on domain 0), announced to and listened on. Left at port 0, Fast DDS 2.9 sends to
// the address at the unicast ports of participant ids 0..15 instead, and does not listen on it at
// all once metatraffic unicast locators are given, so another vendor (which announces to and
// listens on the standard port) would never be heard nor hear taugait (docs/interoperability.md).
void use_standard_spdp_multicast_port(fdds::DomainParticipantQos& qos, std::uint32_t domain) {
  auto& builtin = qos.wire_protocol().builtin;
  const auto& port = qos.wire_protocol().port;
  const std::uint32_t spdp_port = port.portBase + port.domainIDGain * domain + port.offsetd0;
  for (auto it = builtin.initialPeersList.begin(); it != builtin.initialPeersList.end(); ++it) {
    if (!IPLocator::isMulticast(*it) || it->port != 0) continue;
    it->port = spdp_port;
    bool listening = false;
    for (const auto& m : builtin.metatrafficMulticastLocatorList) listening = listening || m == *it;
    if (!listening) builtin.metatrafficMulticastLocatorList.push_back(*it);
  }
}

}  // namespace

fdds::DomainParticipantQos participant_qos(const DdsOptions& options) {
  load_profiles(options);
  fdds::DomainParticipantQos qos;
  auto rc = fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(options.profile, qos);
  if (rc != ReturnCode_t::RETCODE_OK) {
    throw DdsError("unknown DDS profile '" + options.profile + "' (known: " + join(participant_profile_names()) + ")");
  }
  qos.name(options.participant_name);
  use_standard_spdp_multicast_port(qos, options.domain);
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  if (discovery.discoveryProtocol == DiscoveryProtocol_t::CLIENT) {
    const char* env = std::getenv("TAUGAIT_DISCOVERY_SERVER");
    if (!env || !*env) {
      throw DdsError("DDS profile '" + options.profile +
                     "' needs TAUGAIT_DISCOVERY_SERVER=host:port (the `fastdds discovery` server)");
    }
    const ServerAddress addr = parse_server_address(env);
    eprosima::fastrtps::rtps::RemoteServerAttributes server;
    // Server id 0: the GUID prefix `fastdds discovery -i 0` uses (docs/dds.md 2).
    if (!eprosima::fastrtps::rtps::get_server_client_default_guidPrefix(0, server.guidPrefix)) {
      throw DdsError("cannot derive the discovery server's GUID prefix");
    }
    if (!IPLocator::isIPv4(addr.host)) {
      throw DdsError("discovery server host '" + addr.host + "' is not an IPv4 address");
    }
    Locator_t loc;
    IPLocator::setIPv4(loc, addr.host);
    loc.port = addr.port;
    server.metatrafficUnicastLocatorList.push_back(loc);
    discovery.m_DiscoveryServers.push_back(server);
    if (options.monitor) discovery.discoveryProtocol = DiscoveryProtocol_t::SUPER_CLIENT;
  }
  if (options.security_dir) {
    add_security(qos, *options.security_dir, options.security_role.empty() ? "monitor" : options.security_role,
                 options.domain);
  } else if (options.require_security) {
    throw DdsError(
        "DDS Security is required (--require-security / TAUGAIT_REQUIRE_SECURITY) but no security "
        "directory is given (--security-dir / TAUGAIT_SECURITY_DIR)");
  }
  return qos;
}

}  // namespace taugait::dds
