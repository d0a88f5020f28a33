#!/usr/bin/env bash
# Makes a DDS Security set for aquapool in DIR: a CA (identity and permissions CA in
# one), one identity certificate and signed permissions per NAME, the signed
# governance, and a Cyclone DDS XML per NAME (DIR/NAME.xml) that a transport takes as
# TransportOptions::dds_config. ROLE (default: node) picks the permissions: writer and
# admin may publish every aquapool topic; node may publish only barrier arrivals and
# clock samples, so DDS itself refuses its pool writers. Everyone may subscribe to all.
# For tests and trials: the CA key stays in DIR; a real deployment keeps it elsewhere.
#   deploy/dds-security/make-identities.sh DIR animator:writer wall-left:node ...
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 2 ] || { echo "usage: $0 DIR NAME[:ROLE]..." >&2; exit 2; }
dir=$1; shift
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
plugins=/usr/lib/x86_64-linux-gnu/libddsc0debian
for plugin in auth ac crypto; do
  [ -f "$plugins/libdds_security_$plugin.so" ] || { echo "$0: $plugins/libdds_security_$plugin.so is missing (libddsc0debian)" >&2; exit 1; }
done

openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca_key.pem"
openssl req -x509 -new -key "$dir/ca_key.pem" -sha256 -days 3650 -subj "/O=aquapool/CN=aquapool CA" -out "$dir/ca.pem"
openssl smime -sign -in "$here/governance.xml" -text -out "$dir/governance.p7s" \
  -signer "$dir/ca.pem" -inkey "$dir/ca_key.pem"

for entry in "$@"; do
  name=${entry%%:*}
  role=node
  [ "$entry" != "$name" ] && role=${entry#*:}
  case "$role" in
    writer|admin) publish='<topic>aquapool_*</topic>' ;;
    node) publish='<topic>aquapool_barrier_arrival</topic><topic>aquapool_heartbeat</topic><topic>aquapool_clock_*</topic>' ;;
    *) echo "$0: unknown role '$role' for $name (node, writer, admin)" >&2; exit 2 ;;
  esac
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/$name-key.pem"
  openssl req -new -key "$dir/$name-key.pem" -subj "/O=aquapool/CN=$name" -out "$dir/$name.csr"
  openssl x509 -req -in "$dir/$name.csr" -CA "$dir/ca.pem" -CAkey "$dir/ca_key.pem" -CAcreateserial \
    -days 3650 -sha256 -out "$dir/$name.pem" 2>/dev/null
  cat > "$dir/$name-permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>CN=$name,O=aquapool</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2040-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics>$publish</topics></publish>
        <subscribe><topics><topic>aquapool_*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  openssl smime -sign -in "$dir/$name-permissions.xml" -text -out "$dir/$name-permissions.p7s" \
    -signer "$dir/ca.pem" -inkey "$dir/ca_key.pem"
  sed -e "s#@DIR@#$dir#g" -e "s#@NAME@#$name#g" -e "s#@PLUGINS@#$plugins#g" "$here/cyclonedds-secure.xml.in" > "$dir/$name.xml"
done
