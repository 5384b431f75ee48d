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

void grant_topics(const std::string& permissions, IdentityReport& id) {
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

IdentityReport check_identity(const fs::path& dir, const std::string& role, X509* ca, const std::string& permissions) {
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
  if (!permissions.empty()) grant_topics(permissions, id);
  ERR_clear_error();
  return id;
}

struct Directory {
  X509Ptr ca;
  std::string permissions;
  std::vector<std::string> problems;
};

Directory read_directory(const fs::path& dir) {
  Directory d;
  d.ca = load_cert(dir / "ca.cert.pem");
  if (!d.ca) {
    d.problems.push_back((dir / "ca.cert.pem").string() + ": missing or not a PEM certificate");
    return d;
  }
  std::string problem;
  verified_content(dir / "governance.smime", d.ca.get(), problem);
  if (!problem.empty()) d.problems.push_back(problem);
  problem.clear();
  d.permissions = verified_content(dir / "permissions.smime", d.ca.get(), problem);
  if (!problem.empty()) d.problems.push_back(problem);
  return d;
}

}  // namespace

bool SecurityReport::ok() const {
  if (ca_key_present || !problems.empty()) return false;
  return std::all_of(identities.begin(), identities.end(), [](const IdentityReport& i) { return i.problems.empty(); });
}

SecurityReport check_security_dir(const fs::path& dir) {
  SecurityReport r;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    r.problems.push_back(dir.string() + ": not a directory");
    return r;
  }
  r.ca_key_present = fs::exists(dir / "ca.key.pem", ec);
  Directory d = read_directory(dir);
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
  for (const auto& role : roles) r.identities.push_back(check_identity(dir, role, d.ca.get(), d.permissions));
  return r;
}

void require_usable_identity(const fs::path& dir, const std::string& role) {
  Directory d = read_directory(dir);
  if (!d.problems.empty()) throw DdsError("DDS Security: " + d.problems.front());
  const IdentityReport id = check_identity(dir, role, d.ca.get(), d.permissions);
  if (!id.problems.empty()) throw DdsError("DDS Security, identity '" + role + "': " + id.problems.front());
}

}  // namespace taugait::dds
