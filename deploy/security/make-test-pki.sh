#!/usr/bin/env bash
# Makes TEST security material for DDS Security (PKI-DH authentication, signed governance and
# permissions, AES-GCM-GMAC encryption) with Fast DDS's built-in plugins.
#
#   deploy/security/make-test-pki.sh OUT_DIR
#
# Two different CAs sign identities and permissions: Fast DDS 2.9.1 does not carry the fix
# for CVE-2023-24010, so a single CA for both would let a valid identity certificate pass as
# a permissions document signer. A third, unrelated CA signs a 'foreign' identity that the
# stack must reject. Write rights follow DESIGN.md section 2: only the controller writes
# control/thrust_demand, only the gateway the jet/ topics, only the simulator (or, on the
# vessel, its navigation bridge) sim/nav_raw. Every participant may read every topic.
#
# The keys are unencrypted and valid for 30 days: this is for tests and the sim stack, never
# for a vessel. Vessel material is made the same way on an offline machine, by hand.
set -euo pipefail

if [ $# -ne 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  [ $# -eq 1 ] && exit 0 || exit 2
fi
out=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mkdir -p "$out"
cd "$out"

days=30
curve=prime256v1

make_ca() {  # name subject
  openssl ecparam -name $curve -genkey -noout -out "$1_key.pem" 2>/dev/null
  openssl req -new -x509 -key "$1_key.pem" -out "$1_cert.pem" -days $days -subj "$2" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign" 2>/dev/null
}

make_identity() {  # name ca
  openssl ecparam -name $curve -genkey -noout -out "$1_key.pem" 2>/dev/null
  openssl req -new -key "$1_key.pem" -out "$1.csr" -subj "/C=NO/O=USV Recovery Test/CN=$1" 2>/dev/null
  openssl x509 -req -in "$1.csr" -CA "$2_cert.pem" -CAkey "$2_key.pem" -CAcreateserial \
    -out "$1_cert.pem" -days $days -sha256 2>/dev/null
  rm -f "$1.csr"
}

make_ca identity_ca "/C=NO/O=USV Recovery Test/CN=Identity CA"
make_ca permissions_ca "/C=NO/O=USV Recovery Test/CN=Permissions CA"
make_ca foreign_ca "/C=NO/O=Someone Else/CN=Foreign CA"

services="nav_ingest auv_tracker planner guidance controller jet_gateway simulator recorder intruder"
for name in $services; do make_identity "$name" identity_ca; done
make_identity foreign foreign_ca

# Who may publish what (all may subscribe to everything; health is written by all).
publishes() {
  case "$1" in
    nav_ingest) echo "nav/state" ;;
    auv_tracker) echo "auv/state" ;;
    planner) echo "plan/path" ;;
    guidance) echo "mission/state guidance/reference stinger/command" ;;
    controller) echo "control/thrust_demand" ;;
    jet_gateway) echo "jet/thrust_demand jet/keep_alive jet/status" ;;
    simulator) echo "sim/nav_raw sim/auv_fix sim/truth sim/clock stinger/state" ;;
    recorder) echo "" ;;
    intruder) echo "" ;;  # authenticated, but may write nothing but health
  esac
}

now=$(date -u +%Y-%m-%dT%H:%M:%S)
until=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
  echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  for name in $services; do
    echo "    <grant name=\"${name}\">"
    echo "      <subject_name>CN=${name},O=USV Recovery Test,C=NO</subject_name>"
    echo "      <validity><not_before>${now}</not_before><not_after>${until}</not_after></validity>"
    echo "      <allow_rule>"
    echo "        <domains><id_range><min>0</min><max>232</max></id_range></domains>"
    echo "        <publish><topics><topic>health</topic>"
    for topic in $(publishes "$name"); do echo "          <topic>${topic}</topic>"; done
    echo "        </topics></publish>"
    echo "        <subscribe><topics><topic>*</topic></topics></subscribe>"
    echo "      </allow_rule>"
    echo "      <default>DENY</default>"
    echo "    </grant>"
  done
  echo '  </permissions>'
  echo '</dds>'
} > permissions.xml

cp "$here/governance.xml" governance.xml
for doc in governance permissions; do
  openssl smime -sign -in "$doc.xml" -text -out "$doc.smime" \
    -signer permissions_ca_cert.pem -inkey permissions_ca_key.pem 2>/dev/null
done
echo "test PKI written to $out (identity CA, permissions CA, foreign CA; $(echo $services | wc -w) identities + foreign)"
