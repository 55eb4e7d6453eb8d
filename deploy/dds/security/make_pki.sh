#!/bin/sh
# Makes the DDS Security PKI of the roll advisor's DDS domain (README.md next to this file):
#  - identity CA (signs the participants' identity certificates),
#  - permissions CA (signs the governance and permissions documents, S/MIME),
#  - one EC (prime256v1) identity certificate and key per participant: every sensor gateway
#    (--gateway NAME[:ROLE[+ROLE...]], repeatable), roll_advisor, bridge_display, recorder,
#  - governance.xml / permissions.xml and their signed forms governance.p7s / permissions.p7s.
# Existing CA and participant keys in OUT_DIR are kept (rerun to add a gateway: the
# permissions are rewritten and signed again); --reissue NAME makes a participant a new key and
# certificate. Needs openssl (Debian package openssl) and POSIX sh only.
set -eu

usage() {
  echo "usage: $0 --out DIR [--gateway NAME[:ROLE[+ROLE...]]]... [--reissue NAME]..." >&2
  echo "          [--domains MIN-MAX] [--days N] [--organisation O] [--country CC]" >&2
  echo "  ROLE: nav (rt/nav/state), attitude (rt/nav/attitude), wave_radar" >&2
  echo "  (rt/env/wave_spectrum), loading (rt/ship/loading) or all; nav_gateway," >&2
  echo "  motion_sensor, wave_radar and loading_computer have theirs by name. Default: those four." >&2
  exit 2
}

out=""
gateways=""
reissue=""
domain_min=0
domain_max=230
days=825
organisation="ShipAtSea"
country="NO"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="${2:?--out needs a directory}"; shift 2 ;;
    --gateway) gateways="$gateways ${2:?--gateway needs a name}"; shift 2 ;;
    --reissue) reissue="$reissue ${2:?--reissue needs a name}"; shift 2 ;;
    --domains)
      range="${2:?--domains needs MIN-MAX}"
      domain_min="${range%-*}"; domain_max="${range#*-}"; shift 2 ;;
    --days) days="${2:?--days needs a number}"; shift 2 ;;
    --organisation) organisation="${2:?}"; shift 2 ;;
    --country) country="${2:?}"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "$0: unknown argument \"$1\"" >&2; usage ;;
  esac
done
[ -n "$out" ] || usage
# Each gateway publishes only what its role sends (issue 25: any gateway identity could publish
# all the inputs): NAME:ROLES, or a known name alone.
[ -n "$gateways" ] || gateways="nav_gateway motion_sensor wave_radar loading_computer"
gateway_specs=""
gateway_names=""
for spec in $gateways; do
  name="${spec%%:*}"
  if [ "$name" = "$spec" ]; then
    case "$name" in
      nav_gateway) roles=nav ;;
      motion_sensor) roles=attitude ;;
      wave_radar) roles=wave_radar ;;
      loading_computer) roles=loading ;;
      *) echo "$0: --gateway $name needs its role: $name:nav, :attitude, :wave_radar," \
           ":loading or :all (roles joined with +)" >&2; exit 2 ;;
    esac
  else
    roles="${spec#*:}"
  fi
  for role in $(echo "$roles" | tr '+' ' '); do
    case "$role" in
      nav|attitude|wave_radar|loading|all) ;;
      *) echo "$0: --gateway $spec: unknown role \"$role\" (nav, attitude, wave_radar," \
           "loading, all)" >&2; exit 2 ;;
    esac
  done
  gateway_specs="$gateway_specs $name:$roles"
  gateway_names="$gateway_names $name"
done
gateways="$gateway_names"

# The topics a gateway's roles publish.
role_topics() {  # role+role...
  for role in $(echo "$1" | tr '+' ' '); do
    case "$role" in
      nav) echo rt/nav/state ;;
      attitude) echo rt/nav/attitude ;;
      wave_radar) echo rt/env/wave_spectrum ;;
      loading) echo rt/ship/loading ;;
      all) echo rt/nav/state rt/nav/attitude rt/env/wave_spectrum rt/ship/loading ;;
    esac
  done
}
for value in "$domain_min" "$domain_max" "$days"; do
  case "$value" in
    ''|*[!0-9]*) echo "$0: --domains / --days must be whole numbers, got \"$value\"" >&2; exit 2 ;;
  esac
done
[ "$domain_min" -le "$domain_max" ] && [ "$domain_max" -le 230 ] || {
  echo "$0: --domains must be MIN-MAX within 0-230, got $domain_min-$domain_max" >&2; exit 2; }
for name in $gateways roll_advisor bridge_display recorder; do
  case "$name" in
    *[!A-Za-z0-9_-]*|'') echo "$0: participant names are [A-Za-z0-9_-], got \"$name\"" >&2; exit 2 ;;
  esac
done
command -v openssl >/dev/null || { echo "$0: openssl not found (apt-get install openssl)" >&2; exit 1; }

umask 077
mkdir -p "$out"
cd "$out"

# A self-signed EC CA, kept when it exists.
make_ca() {  # name, common name
  [ -f "$1.pem" ] && [ -f "$1.key" ] && return 0
  openssl ecparam -name prime256v1 -genkey -noout -out "$1.key"
  openssl req -new -x509 -key "$1.key" -out "$1.pem" -days $((days * 4)) -sha256 \
    -subj "/C=$country/O=$organisation/CN=$2" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,digitalSignature,keyCertSign,cRLSign"
}

# A participant's key and identity certificate signed by the identity CA, kept when it exists
# (unless reissued).
make_identity() {  # name
  case " $reissue " in *" $1 "*) rm -f "$1/cert.pem" "$1/key.pem" ;; esac
  [ -f "$1/cert.pem" ] && [ -f "$1/key.pem" ] && return 0
  mkdir -p "$1"
  openssl ecparam -name prime256v1 -genkey -noout -out "$1/key.pem"
  openssl req -new -key "$1/key.pem" -out "$1/request.csr" -sha256 \
    -subj "/C=$country/O=$organisation/CN=$1"
  printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' \
    > "$1/extensions.cnf"
  openssl x509 -req -in "$1/request.csr" -CA identity_ca.pem -CAkey identity_ca.key \
    -set_serial "0x$(openssl rand -hex 16)" -days "$days" -sha256 -extfile "$1/extensions.cnf" \
    -out "$1/cert.pem" 2>/dev/null
  rm -f "$1/request.csr" "$1/extensions.cnf"
  openssl verify -CAfile identity_ca.pem "$1/cert.pem" >/dev/null
}

# The subject as Fast DDS compares it: RFC 2253 order.
subject_of() { openssl x509 -in "$1/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'; }

topics_xml() {  # topic...
  printf '          <topics>\n'
  for topic in "$@"; do printf '            <topic>%s</topic>\n' "$topic"; done
  printf '          </topics>\n'
}

# One grant: the participant may publish the first list and subscribe to the second
# ("-" separates them); everything else is denied.
grant_xml() {  # name, publish topics..., -, subscribe topics...
  name="$1"; shift
  publish=""; subscribe=""; side=publish
  for topic in "$@"; do
    if [ "$topic" = "-" ]; then side=subscribe; continue; fi
    if [ $side = publish ]; then publish="$publish $topic"; else subscribe="$subscribe $topic"; fi
  done
  cat <<EOF
    <grant name="$name">
      <subject_name>$(subject_of "$name")</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>$domain_min</min><max>$domain_max</max></id_range>
        </domains>
EOF
  if [ -n "$publish" ]; then
    printf '        <publish>\n'; topics_xml $publish; printf '        </publish>\n'
  fi
  if [ -n "$subscribe" ]; then
    printf '        <subscribe>\n'; topics_xml $subscribe; printf '        </subscribe>\n'
  fi
  cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
EOF
}

sign() {  # document: S/MIME (text, detached-clear) signature by the permissions CA
  openssl smime -sign -text -in "$1.xml" -out "$1.p7s" \
    -signer permissions_ca.pem -inkey permissions_ca.key
  openssl smime -verify -text -in "$1.p7s" -CAfile permissions_ca.pem -out /dev/null 2>/dev/null
}

make_ca identity_ca "ShipAtSea DDS identity CA"
make_ca permissions_ca "ShipAtSea DDS permissions CA"
for name in $gateways roll_advisor bridge_display recorder; do make_identity "$name"; done

inputs="rt/nav/state rt/nav/attitude rt/env/wave_spectrum rt/ship/loading"
outputs="rt/prr/risk rt/prr/risk_v2 rt/prr/polar rt/prr/polar_v2 rt/prr/detection rt/bam/alerts rt/sys/health"
commands="rt/bam/alert_commands"
not_before="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"

# Governance: authenticated participants only, every topic access-controlled and encrypted.
cat > governance.xml <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Made by deploy/dds/security/make_pki.sh; signed copy: governance.p7s. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>$domain_min</min><max>$domain_max</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF

# Permissions: the roles of the project (README.md, "Who may do what").
{
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Made by deploy/dds/security/make_pki.sh; signed copy: permissions.p7s. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="omg_shared_ca_permissions.xsd">
  <permissions>
EOF
  for spec in $gateway_specs; do
    grant_xml "${spec%%:*}" $(role_topics "${spec#*:}") -
  done
  grant_xml roll_advisor $outputs - $inputs $commands
  grant_xml bridge_display $commands - $outputs
  grant_xml recorder - $inputs $outputs $commands
  cat <<EOF
  </permissions>
</dds>
EOF
} > permissions.xml

sign governance
sign permissions
echo "$0: PKI in $(pwd): identity_ca.pem, permissions_ca.pem, governance.p7s, permissions.p7s," \
  "participants:" $gateways roll_advisor bridge_display recorder
