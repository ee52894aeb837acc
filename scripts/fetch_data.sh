#!/usr/bin/env bash
# Downloads the real data the suite and the tests use (DaISy records, SLICOT's published results,
# the Bandai Namco and CMU captures) from their public sources at pinned versions, checks every
# file's SHA-256 against scripts/data_manifest.txt, and lays them out as docs/data.md describes.
#
# Usage: scripts/fetch_data.sh [--dest DIR] [--mirror URL]
#   --dest DIR    where to put the data; default $LOCOID_DATA, else
#                 ${XDG_DATA_HOME:-~/.local/share}/locoid/data, which `locoid suite` and the tests
#                 find without --data (the search order is in docs/data.md)
#   --mirror URL  fetch SOURCE/PATH under URL instead of each source's own base URL (a copy of
#                 the sources, e.g. file:///srv/locoid-mirror; tests/scripts/fetch_data_test.sh)
#
# A file already there with the right checksum is kept, so a rerun fetches only what is missing.
# A download is written to a temporary folder inside DIR and renamed into place only once its
# checksum matches: a wrong checksum is refused and the download removed, and an interrupted run
# leaves nothing behind. The licences and citations are printed and written to DIR/LICENCES.md.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
# Beside the script in the repository; share/locoid/ when installed as bin/locoid-fetch-data.
manifest="$here/data_manifest.txt"
[[ -f "$manifest" ]] || manifest="$here/../share/locoid/data_manifest.txt"

usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }
die() {
  echo "fetch_data: error: $*" >&2
  exit 2
}

dest="${LOCOID_DATA:-${XDG_DATA_HOME:-$HOME/.local/share}/locoid/data}"
mirror=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --dest) [[ $# -ge 2 ]] || die "--dest needs a folder"; dest="$2"; shift 2 ;;
    --mirror) [[ $# -ge 2 ]] || die "--mirror needs a URL"; mirror="${2%/}"; shift 2 ;;
    -h | --help) usage; exit 0 ;;
    *) die "unknown argument '$1' (hint: scripts/fetch_data.sh --help)" ;;
  esac
done
[[ -f "$manifest" ]] || die "$manifest: not found (it is part of the repository and the package)"
for tool in curl sha256sum gunzip unzip; do
  command -v "$tool" >/dev/null || die "$tool not found (hint: scripts/bootstrap.sh installs it)"
done

# The sources: base URL at the pinned version, then the licence and citation printed and written
# beside the data.
declare -A base licence
base[daisy]="https://ftp.esat.kuleuven.be/pub/SISTA/data"
licence[daisy]="DaISy, Database for the Identification of Systems, ed. B. De Moor, KU Leuven ESAT/STADIUS (daisy/*.dat). No licence is stated; cite: B. De Moor, P. De Gersem, B. De Schutter, W. Favoreel, \"DAISY: A database for identification of systems\", Journal A 38(3), 4-5, 1997."
base[slicot-ident-results]="https://sourceforge.net/projects/octave/files/Octave%20Forge%20Packages/control-devel"
licence[slicot-ident-results]="SLICOT's published results of IB01AD/IB01BD/IB01CD on two DaISy records (daisy/reference_results/), by V. Sima, from the octave-forge control-devel archive Ident_results.zip. SLICOT is BSD-3-Clause; cite: SLICOT, the Subroutine Library in Systems and Control Theory, https://www.slicot.org."
base[bandai]="https://github.com/BandaiNamcoResearchInc/Bandai-Namco-Research-Motiondataset/raw/74ead3ba1ae4696404e6086233779f60de8bf9ef"
licence[bandai]="Bandai Namco Research Motion Dataset 1 and 2, commit 74ead3ba (mocap/bandai_namco_*). CC BY-NC 4.0: non-commercial use only, attribute Bandai Namco Research Inc. (the licence text is the LICENSE beside the files, from dataset/Bandai-Namco-Research-Motiondataset-{1,2}/LICENSE); cite: M. Kobayashi et al., \"Motion Capture Dataset for Practical Use of AI-based Motion Editing and Stylization\", arXiv:2306.08861, 2023."
base[bvh11]="https://github.com/yuki-koyama/bvh11/raw/c4c4e6c81cf574d0e9f0260785b33b29a9cb97ad"
licence[bvh11]="CMU Graphics Lab Motion Capture Database, subject 131 (cgspeed BVH conversion, as kept in yuki-koyama/bvh11 resources/, the one version of the file, at commit c4c4e6c8; mocap/cmu_subject131_bvh11/). Free for research and commercial use; acknowledge: \"The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217.\""

mkdir -p "$dest" || die "$dest: cannot create the folder"
dest="$(cd "$dest" && pwd)"
rm -rf "$dest"/.fetch.* # what a killed run (SIGKILL: no trap) left
work="$(mktemp -d "$dest/.fetch.XXXXXX")"
trap 'rm -rf "$work"' EXIT
trap 'exit 130' INT TERM

# download URL FILE: the URL's bytes into FILE, or a message and non-zero.
download() {
  curl --fail --silent --show-error --location --retry 2 --connect-timeout 30 -o "$2" "$1"
}

# The checksums of the files already there, in one sha256sum call (a rerun checks 200 files).
declare -A have # path under $dest -> its SHA-256
while read -r sum path; do
  have["$path"]="$sum"
done < <(cd "$dest" && grep -v '^#' "$manifest" | while read -r _ _ _ path; do
  [[ -f "$path" ]] && printf '%s\0' "$path"
done | xargs -0 -r sha256sum)

declare -A archive_file # URL -> its download in $work, so that an archive is fetched once
fetched=0 kept=0 refused=0 n=0
while read -r sha source remote path; do
  [[ -z "$sha" || "$sha" == \#* ]] && continue
  [[ -n "${base[$source]:-}" ]] || die "$manifest: unknown source '$source' for $path"
  target="$dest/$path"
  if [[ "${have[$path]:-}" == "$sha" ]]; then
    kept=$((kept + 1))
    continue
  fi
  n=$((n + 1))
  member=""
  if [[ "$remote" == *.zip:* ]]; then
    member="${remote#*.zip:}"
    remote="${remote%%:*}"
  fi
  url="${mirror:+$mirror/$source}"
  url="${url:-${base[$source]}}/$remote"
  file="$work/$n"
  if [[ -n "$member" ]]; then
    if [[ -z "${archive_file[$url]:-}" ]]; then
      download "$url" "$work/archive.$n" || {
        echo "fetch_data: failed: $path: cannot download $url" >&2
        refused=$((refused + 1))
        continue
      }
      archive_file[$url]="$work/archive.$n"
    fi
    unzip -p "${archive_file[$url]}" "$member" >"$file" 2>/dev/null || {
      echo "fetch_data: failed: $path: no member $member in $url" >&2
      refused=$((refused + 1))
      continue
    }
  elif [[ "$remote" == *.gz ]]; then
    if ! download "$url" "$file.gz" || ! gunzip -c "$file.gz" >"$file" 2>/dev/null; then
      echo "fetch_data: failed: $path: cannot download and gunzip $url" >&2
      refused=$((refused + 1))
      continue
    fi
  elif ! download "$url" "$file"; then
    echo "fetch_data: failed: $path: cannot download $url" >&2
    refused=$((refused + 1))
    continue
  fi
  got="$(sha256sum <"$file" | cut -d' ' -f1)"
  if [[ "$got" != "$sha" ]]; then
    echo "fetch_data: refused: $path from $url has SHA-256 $got, expected $sha (removed)" >&2
    rm -f "$file"
    refused=$((refused + 1))
    continue
  fi
  mkdir -p "$(dirname "$target")"
  mv -f "$file" "$target"
  fetched=$((fetched + 1))
done <"$manifest"

{
  echo "# Licences and citations of the data in this folder"
  echo
  echo "Written by scripts/fetch_data.sh; every file's SHA-256 is in scripts/data_manifest.txt."
  for source in daisy slicot-ident-results bandai bvh11; do
    echo
    echo "- ${licence[$source]}"
  done
} >"$work/LICENCES.md"
mv -f "$work/LICENCES.md" "$dest/LICENCES.md"
sed -n '5,$p' "$dest/LICENCES.md" | sed '/^$/d'
echo "fetch_data: $fetched fetched, $kept already there, $refused refused or failed, in $dest"
[[ $refused -eq 0 ]] || exit 1
