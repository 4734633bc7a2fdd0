// Parses include/cinecam.h (cbindgen output: regular enough for regular expressions) into
// constants, enums, opaque types, structs and function signatures for the drift checks.
using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.RegularExpressions;

namespace Cinecam.Tests
{
    public sealed class CType
    {
        public string Base;       // "float", "size_t", "cinecam_intrinsics", "char", "void"
        public int Pointers;      // number of '*'
        public bool Const;        // pointee is const
        public override string ToString() { return (Const ? "const " : "") + Base + new string('*', Pointers); }

        public static CType Parse(string text)
        {
            string t = Regex.Replace(text, @"\b(struct|enum)\b", " ");
            var type = new CType { Pointers = t.Count(c => c == '*') };
            t = t.Replace("*", " ");
            type.Const = Regex.IsMatch(t, @"\bconst\b");
            type.Base = Regex.Replace(t, @"\bconst\b", " ").Trim();
            if (type.Base.Contains(" ")) throw new FormatException("cannot read C type '" + text + "'");
            return type;
        }
    }

    public sealed class CField { public string Name; public CType Type; public int ArrayLength; }
    public sealed class CParam { public string Name; public CType Type; }
    public sealed class CFunction { public string Name; public CType Return; public List<CParam> Params = new List<CParam>(); }

    public sealed class HeaderModel
    {
        public Dictionary<string, long> Constants = new Dictionary<string, long>();
        public Dictionary<string, List<KeyValuePair<string, long>>> Enums = new Dictionary<string, List<KeyValuePair<string, long>>>();
        public HashSet<string> Opaque = new HashSet<string>();
        public Dictionary<string, List<CField>> Structs = new Dictionary<string, List<CField>>();
        public List<CFunction> Functions = new List<CFunction>();

        public static HeaderModel Parse(string text)
        {
            var m = new HeaderModel();
            foreach (Match d in Regex.Matches(text, @"^#define\s+(\w+)\s+(-?\d+)\s*$", RegexOptions.Multiline))
                m.Constants[d.Groups[1].Value] = long.Parse(d.Groups[2].Value);
            string code = Regex.Replace(text, @"/\*.*?\*/", " ", RegexOptions.Singleline);
            code = Regex.Replace(code, @"//[^\n]*", " ");
            code = Regex.Replace(code, @"^#[^\n]*", " ", RegexOptions.Multiline);
            code = Regex.Replace(code, @"extern\s+""C""\s*\{|^\s*\}\s*$", " ", RegexOptions.Multiline);

            foreach (Match e in Regex.Matches(code, @"typedef\s+enum\s+(\w+)\s*\{(.*?)\}\s*\w+\s*;", RegexOptions.Singleline))
            {
                var members = new List<KeyValuePair<string, long>>();
                long next = 0;
                foreach (var item in e.Groups[2].Value.Split(',').Select(s => s.Trim()).Where(s => s.Length > 0))
                {
                    var kv = Regex.Match(item, @"^(\w+)(?:\s*=\s*(-?\d+))?$");
                    if (!kv.Success) throw new FormatException("cannot read enum member '" + item + "'");
                    if (kv.Groups[2].Success) next = long.Parse(kv.Groups[2].Value);
                    members.Add(new KeyValuePair<string, long>(kv.Groups[1].Value, next++));
                }
                m.Enums[e.Groups[1].Value] = members;
            }
            foreach (Match o in Regex.Matches(code, @"typedef\s+struct\s+(\w+)\s+(\w+)\s*;"))
                m.Opaque.Add(o.Groups[1].Value);
            foreach (Match s in Regex.Matches(code, @"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*\w+\s*;", RegexOptions.Singleline))
            {
                var fields = new List<CField>();
                foreach (var decl in s.Groups[2].Value.Split(';').Select(x => x.Trim()).Where(x => x.Length > 0))
                {
                    var f = Regex.Match(decl, @"^(.*?)(\w+)\s*(?:\[(\d+)\])?$", RegexOptions.Singleline);
                    if (!f.Success) throw new FormatException("cannot read field '" + decl + "'");
                    fields.Add(new CField
                    {
                        Name = f.Groups[2].Value,
                        Type = CType.Parse(f.Groups[1].Value),
                        ArrayLength = f.Groups[3].Success ? int.Parse(f.Groups[3].Value) : 0,
                    });
                }
                m.Structs[s.Groups[1].Value] = fields;
            }
            string rest = Regex.Replace(code, @"typedef[^;{]*(\{.*?\})?[^;]*;", " ", RegexOptions.Singleline);
            foreach (Match fn in Regex.Matches(rest, @"([\w\s\*]+?)\b(\w+)\s*\(([^)]*)\)\s*;", RegexOptions.Singleline))
            {
                var f = new CFunction { Name = fn.Groups[2].Value, Return = CType.Parse(fn.Groups[1].Value) };
                string ps = fn.Groups[3].Value.Trim();
                if (ps != "void")
                    foreach (var p in ps.Split(',').Select(x => x.Trim()))
                    {
                        var pm = Regex.Match(p, @"^(.*?)(\w+)$", RegexOptions.Singleline);
                        f.Params.Add(new CParam { Name = pm.Groups[2].Value, Type = CType.Parse(pm.Groups[1].Value) });
                    }
                m.Functions.Add(f);
            }
            if (m.Functions.Count == 0 || m.Structs.Count == 0 || m.Enums.Count == 0)
                throw new FormatException("the header parser found nothing; has the header's style changed?");
            return m;
        }
    }
}
