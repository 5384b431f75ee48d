#include <taugait/dds/security_check.hpp>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include <taugait/config/input_file.hpp>
#include <taugait/dds/options.hpp>

namespace taugait::dds {

namespace fs = std::filesystem;

namespace {

template <class T, void (*F)(T*)>
struct Free {
  void operator()(T* p) const { F(p); }
};
using X509Ptr = std::unique_ptr<X509, Free<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Free<EVP_PKEY, EVP_PKEY_free>>;
using BioPtr = std::unique_ptr<BIO, Free<BIO, BIO_free_all>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Free<PKCS7, PKCS7_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Free<X509_STORE, X509_STORE_free>>;

std::string openssl_error() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "unknown reason";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return buf;
}

// A PEM or S/MIME file as a memory BIO, or nullptr when it is not a readable regular file of at
// most 1 MiB (a device or FIFO in a security directory is refused, not read for ever).
BioPtr open_file(const fs::path& p) {
  std::string error;
  const std::string text = config::read_input_file(p, 1u << 20, "a DDS Security file", error);
  if (!error.empty()) return BioPtr(nullptr);
  BioPtr bio(BIO_new(BIO_s_mem()));
  if (bio && BIO_write(bio.get(), text.data(), static_cast<int>(text.size())) != static_cast<int>(text.size()))
    return BioPtr(nullptr);
  return bio;
}

X509Ptr load_cert(const fs::path& p) {
  BioPtr in = open_file(p);
  return X509Ptr(in ? PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr) : nullptr);
}

std::string print_name(X509_NAME* name) {
  BioPtr out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), name, 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string print_time(const ASN1_TIME* t) {
  BioPtr out(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(out.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// "CN=a, OU=b" and "CN=a,OU=b" are the same name.
std::string normalised(std::string dn) {
  std::string out;
  for (std::size_t i = 0; i < dn.size(); ++i) {
    if (dn[i] == ' ' && i > 0 && dn[i - 1] == ',') continue;
    out += dn[i];
  }
  return out;
}

// The signed document's content, or the reason it does not verify against `ca`.
std::string verified_content(const fs::path& p, X509* ca, std::string& problem) {
  BioPtr in = open_file(p);
  if (!in) {
    problem = p.string() + ": cannot be read";
    return "";
  }
  BIO* content_raw = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(in.get(), &content_raw));
  BioPtr content(content_raw);
  if (!p7) {
    problem = p.string() + ": not an S/MIME signed document (" + openssl_error() + ")";
    return "";
  }
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  X509_STORE_set_purpose(store.get(), X509_PURPOSE_ANY);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    problem = p.string() + ": its signature does not verify against ca.cert.pem (" + openssl_error() +
              "): altered, or signed by another CA";
    return "";
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// The domains an element's <domains> lists (<id> and <id_range><min>/<max>), as "0..232, 7".
struct Domains {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
  bool covers(std::uint32_t d) const {
    return std::any_of(ranges.begin(), ranges.end(), [d](const auto& r) { return r.first <= d && d <= r.second; });
  }
  std::string text() const {
    std::string t;
    for (const auto& [lo, hi] : ranges)
      t += (t.empty() ? "" : ", ") + (lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi));
    return t.empty() ? "none" : t;
  }
};

std::uint32_t number(const tinyxml2::XMLElement* e, std::uint32_t otherwise) {
  unsigned v = otherwise;
  if (e && e->QueryUnsignedText(&v) != tinyxml2::XML_SUCCESS) v = otherwise;
  return v;
}

void add_domains(const tinyxml2::XMLElement* parent, Domains& out) {
  const auto* domains = parent ? parent->FirstChildElement("domains") : nullptr;
  for (const auto* e = domains ? domains->FirstChildElement() : nullptr; e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) == "id") {
      const std::uint32_t v = number(e, 0);
      out.ranges.emplace_back(v, v);
    } else if (std::string_view(e->Name()) == "id_range") {
      const std::uint32_t lo = number(e->FirstChildElement("min"), 0);
      out.ranges.emplace_back(lo, number(e->FirstChildElement("max"), 232));
    }
  }
}

// A permissions date-time (XSD dateTime, "2036-01-01T00:00:00", UTC unless it says otherwise:
// a trailing Z or ±hh:mm) as seconds since the epoch, or nullopt when it is not one.
std::optional<std::int64_t> epoch_seconds(const char* text) {
  if (!text) return std::nullopt;
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, sec = 0, used = 0;
  if (std::sscanf(text, "%4d-%2d-%2dT%2d:%2d:%2d%n", &y, &mo, &d, &h, &mi, &sec, &used) != 6) return std::nullopt;
  std::int64_t offset = 0;
  const std::string_view rest(text + used);
  if (rest.size() >= 6 && (rest[0] == '+' || rest[0] == '-')) {
    int oh = 0, om = 0;
    if (std::sscanf(rest.data() + 1, "%2d:%2d", &oh, &om) == 2)
      offset = (rest[0] == '+' ? 1 : -1) * (std::int64_t{oh} * 3600 + std::int64_t{om} * 60);
  }
  // Days from civil (proleptic Gregorian), H. Hinnant's algorithm.
  y -= mo <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * static_cast<unsigned>(mo + (mo > 2 ? -3 : 9)) + 2) / 5 + static_cast<unsigned>(d) - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const std::int64_t days = era * 146097 + static_cast<std::int64_t>(doe) - 719468;
  return days * 86400 + std::int64_t{h} * 3600 + std::int64_t{mi} * 60 + sec - offset;
}

// What the governance requires that the guard and Fast DDS 2.9.1 can enforce, and whether it
// covers `domain`.
void check_governance(const std::string& governance, std::optional<std::uint32_t> domain,
                      std::vector<std::string>& problems) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(governance.c_str(), governance.size()) != tinyxml2::XML_SUCCESS) {
    problems.push_back("governance.smime: its document is not XML");
    return;
  }
  const auto* root = doc.FirstChildElement("dds");
  const auto* rules = root ? root->FirstChildElement("domain_access_rules") : nullptr;
  Domains all;
  for (const auto* r = rules ? rules->FirstChildElement("domain_rule") : nullptr; r;
       r = r->NextSiblingElement("domain_rule")) {
    add_domains(r, all);
    const auto* topics = r->FirstChildElement("topic_access_rules");
    for (const auto* t = topics ? topics->FirstChildElement("topic_rule") : nullptr; t;
         t = t->NextSiblingElement("topic_rule")) {
      const auto* expr = t->FirstChildElement("topic_expression");
      const std::string name = expr && expr->GetText() ? expr->GetText() : "?";
      const auto* meta = t->FirstChildElement("metadata_protection_kind");
      const auto* data = t->FirstChildElement("data_protection_kind");
      const std::string meta_kind = meta && meta->GetText() ? meta->GetText() : "NONE";
      const std::string data_kind = data && data->GetText() ? data->GetText() : "NONE";
      if (meta_kind == "NONE")
        problems.push_back("governance.smime: topic rule '" + name +
                           "' has metadata_protection_kind NONE; taugait drops every clear submessage on a user "
                           "endpoint (Fast DDS 2.9.1 would take forged ones), so every topic must be SIGN or ENCRYPT");
      if (data_kind.rfind("SIGN", 0) == 0)
        problems.push_back("governance.smime: topic rule '" + name + "' has data_protection_kind " + data_kind +
                           ", which Fast DDS 2.9.1 delivers no sample of; use ENCRYPT or NONE");
    }
  }
  if (domain && !all.covers(*domain))
    problems.push_back("governance.smime: no domain_rule covers domain " + std::to_string(*domain) + " (it covers " +
                       all.text() + "); a participant there would be refused by every peer");
}

void grant_topics(const std::string& permissions, IdentityReport& id, std::optional<std::uint32_t> domain,
                  std::chrono::system_clock::time_point now) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(permissions.c_str(), permissions.size()) != tinyxml2::XML_SUCCESS) {
    id.problems.push_back("permissions.smime: its document is not XML");
    return;
  }
  const auto* root = doc.FirstChildElement("dds");
  const auto* perms = root ? root->FirstChildElement("permissions") : nullptr;
  bool found = false;
  for (const auto* g = perms ? perms->FirstChildElement("grant") : nullptr; g; g = g->NextSiblingElement("grant")) {
    const auto* subject = g->FirstChildElement("subject_name");
    if (!subject || !subject->GetText() || normalised(subject->GetText()) != normalised(id.subject)) continue;
    found = true;
    const std::string grant = g->Attribute("name") ? g->Attribute("name") : id.subject;
    const auto* validity = g->FirstChildElement("validity");
    const auto* before = validity ? validity->FirstChildElement("not_before") : nullptr;
    const auto* after = validity ? validity->FirstChildElement("not_after") : nullptr;
    const auto from = epoch_seconds(before ? before->GetText() : nullptr);
    const auto until = epoch_seconds(after ? after->GetText() : nullptr);
    const std::int64_t now_s = std::chrono::duration_cast<std::chrono::seconds>(now.time_since_epoch()).count();
    if (!from || !until)
      id.problems.push_back("permissions.smime: grant '" + grant +
                            "' has no readable validity (not_before, not_after)");
    else if (now_s < *from)
      id.problems.push_back("permissions.smime: grant '" + grant + "' is not valid before " + before->GetText());
    else if (now_s > *until)
      id.problems.push_back("permissions.smime: grant '" + grant + "' expired on " + std::string(after->GetText()));
    Domains allowed;
    for (const auto* rule = g->FirstChildElement("allow_rule"); rule; rule = rule->NextSiblingElement("allow_rule"))
      add_domains(rule, allowed);
    const auto* fallback = g->FirstChildElement("default");
    const bool default_allow = fallback && fallback->GetText() && std::string_view(fallback->GetText()) == "ALLOW";
    if (domain && !default_allow && !allowed.covers(*domain))
      id.problems.push_back("permissions.smime: grant '" + grant + "' allows nothing on domain " +
                            std::to_string(*domain) + " (its allow rules cover " + allowed.text() + ")");
    for (const auto* rule = g->FirstChildElement("allow_rule"); rule; rule = rule->NextSiblingElement("allow_rule")) {
      for (const char* kind : {"publish", "subscribe"}) {
        for (const auto* ps = rule->FirstChildElement(kind); ps; ps = ps->NextSiblingElement(kind)) {
          const auto* topics = ps->FirstChildElement("topics");
          for (const auto* t = topics ? topics->FirstChildElement("topic") : nullptr; t;
               t = t->NextSiblingElement("topic"))
            (std::string(kind) == "publish" ? id.publish : id.subscribe).push_back(t->GetText() ? t->GetText() : "");
        }
      }
    }
  }
  if (!found) id.problems.push_back("permissions.smime has no grant for the subject '" + id.subject + "'");
}

IdentityReport check_identity(const fs::path& dir, const std::string& role, X509* ca, const std::string& permissions,
                              std::optional<std::uint32_t> domain, std::chrono::system_clock::time_point now) {
  IdentityReport id;
  id.role = role;
  const fs::path cert_path = dir / (role + ".cert.pem"), key_path = dir / (role + ".key.pem");
  X509Ptr cert = load_cert(cert_path);
  if (!cert) {
    id.problems.push_back(cert_path.string() + ": not a PEM certificate (" + openssl_error() + ")");
    return id;
  }
  id.subject = print_name(X509_get_subject_name(cert.get()));
  id.valid_until = print_time(X509_get0_notAfter(cert.get()));
  if (ca) {
    KeyPtr ca_key(X509_get_pubkey(ca));
    if (!ca_key || X509_verify(cert.get(), ca_key.get()) != 1)
      id.problems.push_back(cert_path.string() + ": not signed by this directory's ca.cert.pem");
  }
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) < 0)
    id.problems.push_back(cert_path.string() + ": expired on " + id.valid_until);
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) > 0)
    id.problems.push_back(cert_path.string() + ": not valid before " + print_time(X509_get0_notBefore(cert.get())));
  BioPtr kin = open_file(key_path);
  KeyPtr key(kin ? PEM_read_bio_PrivateKey(kin.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!key)
    id.problems.push_back(key_path.string() +
                          ": missing or not a PEM private key (passphrase-protected keys are not supported)");
  else if (X509_check_private_key(cert.get(), key.get()) != 1)
    id.problems.push_back(key_path.string() + ": does not belong to " + cert_path.filename().string());
  std::error_code ec;
  const fs::perms mode = fs::status(key_path, ec).permissions();
  constexpr fs::perms others = fs::perms::group_all | fs::perms::others_all;
  if (!ec && (mode & others) != fs::perms::none) {
    char octal[8];
    std::snprintf(octal, sizeof octal, "%04o", static_cast<unsigned>(mode) & 07777u);
    id.problems.push_back(key_path.string() + ": readable or writable by others (mode " + octal +
                          "); a private key must be its owner's alone: chmod 600 it");
  }
  if (!permissions.empty()) grant_topics(permissions, id, domain, now);
  ERR_clear_error();
  return id;
}

struct Directory {
  X509Ptr ca;
  std::string permissions;
  std::vector<std::string> problems;
  std::string ca_key_file;  // a file in it that is the CA's private key, whatever its name
};

// The first file of `dir` that holds the private key of `ca`'s public key.
std::string find_ca_key(const fs::path& dir, X509* ca) {
  KeyPtr ca_public(X509_get_pubkey(ca));
  if (!ca_public) return "";
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    BioPtr in = open_file(f);
    KeyPtr key(in ? PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr) : nullptr);
    ERR_clear_error();
    if (key && EVP_PKEY_eq(key.get(), ca_public.get()) == 1) return f.filename().string();
  }
  return "";
}

Directory read_directory(const fs::path& dir, std::optional<std::uint32_t> domain) {
  Directory d;
  d.ca = load_cert(dir / "ca.cert.pem");
  if (!d.ca) {
    d.problems.push_back((dir / "ca.cert.pem").string() + ": missing or not a PEM certificate");
    return d;
  }
  d.ca_key_file = find_ca_key(dir, d.ca.get());
  std::string problem;
  const std::string governance = verified_content(dir / "governance.smime", d.ca.get(), problem);
  if (!problem.empty()) d.problems.push_back(problem);
  if (!governance.empty()) check_governance(governance, domain, d.problems);
  problem.clear();
  d.permissions = verified_content(dir / "permissions.smime", d.ca.get(), problem);
  if (!problem.empty()) d.problems.push_back(problem);
  return d;
}

}  // namespace

fs::path role_directory(const fs::path& dir, const std::string& role) {
  std::error_code ec;
  if (fs::exists(dir / "ca.cert.pem", ec) || !fs::is_directory(dir / role, ec)) return dir;
  if (fs::exists(dir / "ca" / "ca.key.pem", ec))
    throw DdsError("DDS Security: '" + dir.string() +
                   "' holds the CA's directory (ca/ with ca.key.pem); refusing to run with it. Give this host only the "
                   "role directories it needs (for `taugait evolve`: make_certs.sh's DIR/evolve-host) and keep DIR/ca "
                   "offline");
  return dir / role;
}

bool SecurityReport::ok() const {
  if (ca_key_present || !problems.empty()) return false;
  return std::all_of(identities.begin(), identities.end(), [](const IdentityReport& i) { return i.problems.empty(); });
}

SecurityReport check_security_dir(const fs::path& dir, std::optional<std::uint32_t> domain,
                                  std::chrono::system_clock::time_point now) {
  SecurityReport r;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    r.problems.push_back(dir.string() + ": not a directory");
    return r;
  }
  Directory d = read_directory(dir, domain);
  r.ca_key_file = fs::exists(dir / "ca.key.pem", ec) ? "ca.key.pem" : d.ca_key_file;
  r.ca_key_present = !r.ca_key_file.empty();
  r.problems = d.problems;
  std::vector<std::string> roles;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::string suffix = ".cert.pem";
    if (name.size() > suffix.size() && name.ends_with(suffix) && name != "ca.cert.pem")
      roles.push_back(name.substr(0, name.size() - suffix.size()));
  }
  std::sort(roles.begin(), roles.end());
  if (roles.empty()) r.problems.push_back(dir.string() + ": no <role>.cert.pem in it");
  for (const auto& role : roles)
    r.identities.push_back(check_identity(dir, role, d.ca.get(), d.permissions, domain, now));
  return r;
}

void require_usable_identity(const fs::path& dir, const std::string& role, std::uint32_t domain) {
  Directory d = read_directory(dir, domain);
  if (!d.ca_key_file.empty())
    throw DdsError("DDS Security: '" + (dir / d.ca_key_file).string() +
                   "' is the CA's private key; refusing to run with it. Keep DIR/ca offline and give each host the "
                   "directory scripts/make_certs.sh made for its role");
  if (!d.problems.empty()) throw DdsError("DDS Security: " + d.problems.front());
  const IdentityReport id =
      check_identity(dir, role, d.ca.get(), d.permissions, domain, std::chrono::system_clock::now());
  if (!id.problems.empty()) throw DdsError("DDS Security, identity '" + role + "': " + id.problems.front());
}

}  // namespace taugait::dds
