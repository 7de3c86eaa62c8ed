#include "groundcell/dds_security.hpp"

#include <filesystem>

#include "groundcell/error.hpp"

namespace groundcell {

namespace fs = std::filesystem;

PkiFiles PkiFilesOf(const DdsIdentity& id) {
  const std::string d = fs::absolute(id.pki_dir).lexically_normal().string();
  return {d + "/ca.pem", d + "/crl.pem", d + "/governance.p7s", d + "/identities/" + id.name + ".pem",
          d + "/identities/" + id.name + ".key", d + "/permissions/" + id.name + ".p7s"};
}

namespace {

PkiFiles CheckedFiles(const DdsIdentity& id) {
  const PkiFiles f = PkiFilesOf(id);
  for (const std::string* p : {&f.ca, &f.crl, &f.governance}) {
    if (!fs::exists(*p)) throw Error(*p + ": no PKI here (make one with `groundcell pki init`)");
  }
  for (const std::string* p : {&f.certificate, &f.key, &f.permissions}) {
    if (!fs::exists(*p)) {
      throw Error(*p + ": no identity '" + id.name + "' in the PKI (add it with `groundcell pki regen " + id.name + "`)");
    }
  }
  return f;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> FastDdsSecurityProperties(const DdsIdentity& id) {
  if (!id.secure()) return {};
  const PkiFiles f = CheckedFiles(id);
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.", access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {auth + "identity_ca", "file://" + f.ca},
          {auth + "identity_certificate", "file://" + f.certificate},
          {auth + "private_key", "file://" + f.key},
          {auth + "identity_crl", "file://" + f.crl},  // a revoked identity is refused at its handshake
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", "file://" + f.ca},
          {access + "governance", "file://" + f.governance},
          {access + "permissions", "file://" + f.permissions},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

std::string CycloneSecurityXml(const DdsIdentity& id) {
  const PkiFiles f = CheckedFiles(id);
  // the plugin libraries by their plain names: Debian's libddsc finds them in its private directory
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\"><Security>"
         "<Authentication><Library path=\"dds_security_auth\" initFunction=\"init_authentication\" "
         "finalizeFunction=\"finalize_authentication\"/><IdentityCA>file://" + f.ca +
         "</IdentityCA><IdentityCertificate>file://" + f.certificate + "</IdentityCertificate><PrivateKey>file://" +
         f.key + "</PrivateKey><CRL>file://" + f.crl + "</CRL></Authentication>"
         "<Cryptographic><Library path=\"dds_security_crypto\" initFunction=\"init_crypto\" "
         "finalizeFunction=\"finalize_crypto\"/></Cryptographic>"
         "<AccessControl><Library path=\"dds_security_ac\" initFunction=\"init_access_control\" "
         "finalizeFunction=\"finalize_access_control\"/><PermissionsCA>file://" + f.ca +
         "</PermissionsCA><Governance>file://" + f.governance + "</Governance><Permissions>file://" +
         f.permissions + "</Permissions></AccessControl></Security></Domain></CycloneDDS>\n";
}

}  // namespace groundcell
