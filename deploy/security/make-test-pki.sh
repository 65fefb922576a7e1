#!/usr/bin/env bash
# Makes TEST security material for DDS Security (PKI-DH authentication, signed governance and
# permissions, AES-GCM-GMAC encryption) with Fast DDS's built-in plugins.
#
#   deploy/security/make-test-pki.sh OUT_DIR
#
# Two different CAs sign identities and permissions: Fast DDS 2.9.1 does not carry the fix
# for CVE-2023-24010, so a single CA for both would let a valid identity certificate pass as
# a permissions document signer. Write rights follow DESIGN.md section 2: only the controller
# writes control/thrust_demand, only the gateway the jet commands (jet/thrust_demand,
# jet/keep_alive), only the simulator or, on the vessel, its navigation bridge (vessel_nav)
# sim/nav_raw; jet/status comes from the jets (the simulator). Every identity may read every
# topic and write health; 'usv_stack' (the launcher) and 'intruder' write nothing else.
#
# Two attacker kits for the tests, each a complete security folder of its own:
#   OUT_DIR/foreign/  a 'foreign' identity, governance and permissions from an unrelated CA
#                     (the stack must never authenticate it);
#   OUT_DIR/forged/   the genuine 'intruder' identity with permissions to write every topic,
#                     signed by a rogue permissions CA (the stack must refuse its writers).
#
# The keys are unencrypted and valid for 30 days: this is for tests and the sim stack, never
# for a vessel. Vessel material is made the same way on an offline machine, by hand.
set -euo pipefail
set -f  # no globbing: "*" is a topic expression here

if [ $# -ne 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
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
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" 2>/dev/null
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

services="nav_ingest auv_tracker planner guidance controller jet_gateway simulator recorder"
services="$services usv_stack vessel_nav intruder"
for name in $services; do make_identity "$name" identity_ca; done

# Who may publish what besides health (every identity writes its own health report).
publishes() {
  case "$1" in
    nav_ingest) echo "nav/state" ;;
    auv_tracker) echo "auv/state" ;;
    planner) echo "plan/path" ;;
    guidance) echo "mission/state guidance/reference stinger/command" ;;
    controller) echo "control/thrust_demand" ;;
    jet_gateway) echo "jet/thrust_demand jet/keep_alive" ;;
    simulator) echo "sim/nav_raw sim/auv_fix sim/truth sim/clock stinger/state jet/status" ;;
    vessel_nav) echo "sim/nav_raw" ;;  # the vessel's navigation bridge
    everything) echo "*" ;;            # attacker kits only
    *) echo "" ;;                      # recorder, usv_stack, intruder: nothing else
  esac
}

# write_permissions FILE RIGHTS NAME...: one grant per NAME; RIGHTS is 'own' (publishes NAME)
# or 'everything'.
write_permissions() {
  local file=$1 rights=$2
  shift 2
  local now until name topic
  now=$(date -u -d "-1 hour" +%Y-%m-%dT%H:%M:%S)
  until=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
    echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
    echo '  <permissions>'
    for name in "$@"; do
      echo "    <grant name=\"${name}\">"
      echo "      <subject_name>CN=${name},O=USV Recovery Test,C=NO</subject_name>"
      echo "      <validity><not_before>${now}</not_before><not_after>${until}</not_after></validity>"
      echo "      <allow_rule>"
      echo "        <domains><id_range><min>0</min><max>232</max></id_range></domains>"
      echo "        <publish><topics><topic>health</topic>"
      for topic in $(publishes "$([ "$rights" = own ] && echo "$name" || echo "$rights")"); do
        echo "          <topic>${topic}</topic>"
      done
      echo "        </topics></publish>"
      echo "        <subscribe><topics><topic>*</topic></topics></subscribe>"
      echo "      </allow_rule>"
      echo "      <default>DENY</default>"
      echo "    </grant>"
    done
    echo '  </permissions>'
    echo '</dds>'
  } > "$file"
}

sign() {  # document.xml signer_ca -> document.smime
  openssl smime -sign -in "$1" -text -out "${1%.xml}.smime" \
    -signer "$2_cert.pem" -inkey "$2_key.pem" 2>/dev/null
}

write_permissions permissions.xml own $services
cp "$here/governance.xml" governance.xml
sign governance.xml permissions_ca
sign permissions.xml permissions_ca

# Attacker kit 1: everything from an unrelated CA.
mkdir -p foreign
(
  cd foreign
  make_ca foreign_ca "/C=NO/O=Someone Else/CN=Foreign CA"
  make_identity foreign foreign_ca
  cp foreign_ca_cert.pem identity_ca_cert.pem
  cp foreign_ca_cert.pem permissions_ca_cert.pem
  write_permissions permissions.xml everything foreign
  cp "$here/governance.xml" governance.xml
  sign governance.xml foreign_ca
  sign permissions.xml foreign_ca
)

# Attacker kit 2: a genuine identity, forged permissions.
mkdir -p forged
(
  cd forged
  make_ca rogue_permissions_ca "/C=NO/O=USV Recovery Test/CN=Permissions CA"
  cp ../identity_ca_cert.pem ../intruder_cert.pem ../intruder_key.pem .
  cp rogue_permissions_ca_cert.pem permissions_ca_cert.pem
  write_permissions permissions.xml everything intruder
  cp "$here/governance.xml" governance.xml
  sign governance.xml rogue_permissions_ca
  sign permissions.xml rogue_permissions_ca
)
echo "test PKI written to $out (identity CA, permissions CA; $(echo $services | wc -w) identities;" \
  "attacker kits foreign/ and forged/)"
